// iq_column_summary: the Fig. 7.3 measure from iq_run reports of column scenarios
// (config/scenarios/fig7_3_column_N.yaml): for each run, N (followers + the front robot) and the
// time from the first follower's search start until the last follower has its first coalition,
// the mean time to coalition and the messages sent; writes DIR/fig7_3.csv and DIR/fig7_3.png.
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <fstream>
#include <iostream>
#include <limits>

#include "plot.hpp"

int main(int argc, char** argv) {
  std::vector<std::string> runs;
  std::string out = ".";
  CLI::App app{"iq_column_summary: time until the last robot of a column has its coalition (Fig. 7.3)"};
  app.add_option("runs", runs, "iq_run output directories (each with report.json)")->required();
  app.add_option("--out", out, "where to write fig7_3.csv and fig7_3.png")->capture_default_str();
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  struct Row {
    int n;
    double last, mean;
    long messages;
    int formed;
    double grand_quality;  ///< quality of the largest first coalition (the grand coalition)
    int grand_size;
  };
  std::vector<Row> rows;
  for (const auto& dir : runs) {
    std::ifstream f(dir + "/report.json");
    if (!f) {
      std::cerr << "iq_column_summary: " << dir << "/report.json: cannot open\n";
      return 2;
    }
    const auto r = nlohmann::json::parse(f, nullptr, false);
    if (!r.is_object() || !r.contains("tasks") || !r.contains("robots")) {
      std::cerr << "iq_column_summary: " << dir << "/report.json: not an iq_run report\n";
      return 2;
    }
    Row row{static_cast<int>(r["robots"].size()), 0.0, 0.0, 0, 0, std::nan(""), 0};
    double start = std::numeric_limits<double>::infinity(), last = -1.0, sum = 0.0;
    int self_sufficient = 0;  // the front robot's own task: a coalition of one, not a follower's
    for (const auto& t : r["tasks"]) {
      const bool alone = t.contains("coalitions") && !t["coalitions"].empty() &&
                         t["coalitions"][0]["members"].size() <= 1;
      if (alone) {
        ++self_sufficient;
        continue;
      }
      if (t.contains("started_s")) start = std::min(start, t["started_s"].get<double>());
      if (!t.contains("coalitions") || t["coalitions"].empty()) continue;
      const auto& c = t["coalitions"][0];
      last = std::max(last, c["formed_at_s"].get<double>());
      sum += c["time_to_coalition_s"].get<double>();
      const int size = static_cast<int>(c["members"].size());
      if (size > row.grand_size) {
        row.grand_size = size;
        row.grand_quality = c["quality"].get<double>();
      }
      ++row.formed;
    }
    for (const auto& [id, robot] : r["robots"].items()) row.messages += robot.value("messages_sent", 0L);
    const int followers = static_cast<int>(r["tasks"].size()) - self_sufficient;
    row.last = row.formed == followers && std::isfinite(start) ? last - start : std::nan("");
    row.mean = row.formed > 0 ? sum / row.formed : std::nan("");
    rows.push_back(row);
  }
  std::sort(rows.begin(), rows.end(), [](const Row& a, const Row& b) { return a.n < b.n; });
  std::ofstream csv(out + "/fig7_3.csv");
  csv << "n,followers_with_coalition,time_to_last_coalition_s,mean_time_to_coalition_s,messages_sent,grand_coalition_size,grand_coalition_quality\n";
  namespace plot = iq::alloc::plot;
  plot::Series last{"until the last robot has its coalition", plot::MethodColor(0), {}, {}, {}};
  plot::Series mean{"mean time to coalition per follower", plot::MethodColor(1), {}, {}, {}};
  mean.marker = 1;
  for (const auto& row : rows) {
    csv << row.n << "," << row.formed << "," << row.last << "," << row.mean << "," << row.messages << "," << row.grand_size << ","
        << row.grand_quality << "\n";
    std::cout << "N=" << row.n << " followers with a coalition " << row.formed << "/" << row.n - 1
              << ", last coalition after " << row.last << " s, mean " << row.mean << " s, messages "
              << row.messages << ", grand coalition of " << row.grand_size << " quality "
              << row.grand_quality << "\n";
    if (std::isfinite(row.last)) {
      last.x.push_back(row.n);
      last.y.push_back(row.last);
    }
    if (std::isfinite(row.mean)) {
      mean.x.push_back(row.n);
      mean.y.push_back(row.mean);
    }
  }
  plot::Panel panel;
  panel.title = "column of N robots, only the front one localises (end to end, event driven)";
  panel.x_label = "N";
  panel.y_label = "seconds after the search started";
  panel.y_min = 0.0;
  panel.series = {last, mean};
  cv::Mat fig = plot::NewFigure(900, 600, "Fig. 7.3: time to coalition in a column");
  plot::DrawPanel(fig, cv::Rect(0, 40, 900, 560), panel);
  try {
    plot::Save(fig, out + "/fig7_3.png");
  } catch (const std::exception& e) {
    std::cerr << "iq_column_summary: " << e.what() << "\n";
    return 3;
  }
  std::cout << "wrote " << out << "/fig7_3.csv and " << out << "/fig7_3.png\n";
  return 0;
}
