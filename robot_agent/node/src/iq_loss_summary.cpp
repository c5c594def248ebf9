// iq_loss_summary: the message-loss experiment (issue "The robot bus under faults", item 2) from
// iq_run reports: runs grouped by scenario and injected loss (report.json's "network"), and per
// group the tasks done, the time to coalition (each task's first coalition, from its search
// start), the messages re-sent and lost. Prints a markdown table, writes DIR/loss.csv and
// DIR/loss.png (time to coalition and tasks done against the loss, a line per scenario).
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <string>
#include <vector>

#include "plot.hpp"

namespace {

double Median(std::vector<double> v) {
  if (v.empty()) return std::nan("");
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

struct Run {
  int tasks{0}, done{0};
  std::vector<double> time_to_coalition;  ///< per task that formed one
  double max_time_to_coalition{std::nan("")};
  long resent{0}, sent{0};
};

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> runs;
  std::string out = ".";
  CLI::App app{"iq_loss_summary: tasks done, time to coalition and re-sent messages against injected message loss"};
  app.add_option("runs", runs, "iq_run output directories (each with report.json)")->required();
  app.add_option("--out", out, "where to write loss.csv and loss.png")->capture_default_str();
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  std::map<std::string, std::map<double, std::vector<Run>>> groups;  // scenario -> loss -> runs
  for (const auto& dir : runs) {
    std::ifstream f(dir + "/report.json");
    if (!f) {
      std::cerr << "iq_loss_summary: " << dir << "/report.json: cannot open\n";
      return 2;
    }
    const auto r = nlohmann::json::parse(f, nullptr, false);
    if (!r.is_object() || !r.contains("tasks") || !r.contains("robots")) {
      std::cerr << "iq_loss_summary: " << dir << "/report.json: not an iq_run report\n";
      return 2;
    }
    const double loss = r.contains("network") ? r["network"].value("loss", 0.0) : 0.0;
    std::string scenario = r.value("scenario", dir);
    scenario = scenario.substr(scenario.find_last_of('/') + 1);
    if (scenario.size() > 5 && scenario.substr(scenario.size() - 5) == ".yaml") scenario.resize(scenario.size() - 5);
    Run run;
    for (const auto& t : r["tasks"]) {
      ++run.tasks;
      run.done += t.value("outcome", "") == "done";
      if (t.contains("coalitions") && !t["coalitions"].empty() && t["coalitions"][0].contains("time_to_coalition_s"))
        run.time_to_coalition.push_back(t["coalitions"][0]["time_to_coalition_s"].get<double>());
    }
    if (!run.time_to_coalition.empty())
      run.max_time_to_coalition = *std::max_element(run.time_to_coalition.begin(), run.time_to_coalition.end());
    for (const auto& [id, robot] : r["robots"].items()) {
      run.resent += robot.value("messages_resent", 0L);
      run.sent += robot.value("messages_sent", 0L);
    }
    groups[scenario][loss].push_back(run);
  }

  std::error_code made;
  std::filesystem::create_directories(out, made);  // like iq_run --out
  std::ofstream csv(out + "/loss.csv");
  if (!csv) {
    std::cerr << "iq_loss_summary: cannot write " << out << "/loss.csv"
              << (made ? " (cannot create the folder: " + made.message() + ")" : "") << "\n";
    return 2;
  }
  csv << "scenario,loss,runs,tasks,tasks_done,median_time_to_coalition_s,max_time_to_coalition_s,"
         "median_messages_sent,median_messages_resent\n";
  std::cout << "| scenario | loss | runs | tasks done | time to coalition (s), median [max] | "
               "last coalition vs lossless | messages sent, median | re-sent, median |\n"
               "| --- | --- | --- | --- | --- | --- | --- | --- |\n";
  iq::alloc::plot::Panel time_panel{"Time to coalition", "injected loss (%)", "median time to coalition (s)", {}};
  time_panel.y_min = 0;
  iq::alloc::plot::Panel done_panel{"Tasks done", "injected loss (%)", "tasks done (%)", {}};
  done_panel.y_min = 0;
  done_panel.y_max = 105;
  int color = 0;
  for (const auto& [scenario, by_loss] : groups) {
    iq::alloc::plot::Series ts{scenario, iq::alloc::plot::MethodColor(color), {}, {}, {}};
    iq::alloc::plot::Series ds{scenario, iq::alloc::plot::MethodColor(color), {}, {}, {}};
    ts.marker = ds.marker = color % 4;
    ++color;
    double lossless_last = std::nan("");
    for (const auto& [loss, rs] : by_loss) {
      int tasks = 0, done = 0;
      std::vector<double> ttc, last, sent, resent;
      for (const auto& run : rs) {
        tasks += run.tasks;
        done += run.done;
        ttc.insert(ttc.end(), run.time_to_coalition.begin(), run.time_to_coalition.end());
        if (!std::isnan(run.max_time_to_coalition)) last.push_back(run.max_time_to_coalition);
        sent.push_back(static_cast<double>(run.sent));
        resent.push_back(static_cast<double>(run.resent));
      }
      const double med = Median(ttc), med_last = Median(last);
      const double worst = ttc.empty() ? std::nan("") : *std::max_element(ttc.begin(), ttc.end());
      if (loss == 0.0) lossless_last = med_last;
      char ratio[32] = "-";
      if (!std::isnan(lossless_last) && lossless_last > 0 && !std::isnan(med_last))
        std::snprintf(ratio, sizeof ratio, "%.1fx", med_last / lossless_last);
      std::printf("| %s | %.0f %% | %zu | %d of %d | %.2f [%.2f] | %s | %.0f | %.0f |\n", scenario.c_str(), loss * 100,
                  rs.size(), done, tasks, med, worst, ratio, Median(sent), Median(resent));
      csv << scenario << "," << loss << "," << rs.size() << "," << tasks << "," << done << "," << med << "," << worst
          << "," << Median(sent) << "," << Median(resent) << "\n";
      ts.x.push_back(loss * 100);
      ts.y.push_back(med);
      ds.x.push_back(loss * 100);
      ds.y.push_back(tasks ? 100.0 * done / tasks : 0.0);
    }
    time_panel.series.push_back(ts);
    done_panel.series.push_back(ds);
  }
  cv::Mat fig = iq::alloc::plot::NewFigure(1200, 520, "Coalitions under injected message loss (iq_run, real LCM)");
  iq::alloc::plot::DrawPanel(fig, cv::Rect(0, 40, 600, 470), time_panel);
  iq::alloc::plot::DrawPanel(fig, cv::Rect(600, 40, 600, 470), done_panel);
  try {
    iq::alloc::plot::Save(fig, out + "/loss.png");
  } catch (const std::exception& e) {
    std::cerr << "iq_loss_summary: " << e.what() << "\n";
    return 2;
  }
  std::fflush(stdout);
  std::cerr << "iq_loss_summary: wrote " << out << "/loss.csv and " << out << "/loss.png\n";
  return 0;
}
