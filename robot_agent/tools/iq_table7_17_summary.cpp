// iq_table7_17_summary: Table 7.17 (Zhang 2012, Sec. 7.5.2) from iq_run reports of the ten random
// configurations (config/scenarios/table7_17_N.yaml) and iq_feasible outputs. Writes
// DIR/table7_17.csv, DIR/table7_17_table.md and DIR/table7_17.png (bars, log scale).
//
// Per configuration:
//  - Foll. Enab.: followers whose task got a coalition (report.json tasks[].coalitions non-empty);
//  - Exec. / Exec. n.s.a. (as Table 7.17 defines them: coalitions of the team, each counted once):
//    the union over the followers of the member sets of at least two robots (at most three for
//    n.s.a.) each follower's agent counted executable, from the "executable_sets" of its first
//    "coalition" event in RUN/logs/<robot>.log, else of report.json followers.<id> (a follower that
//    formed none); "n/a" for runs of agents that did not report their sets;
//  - Exec. sum / Exec. sum n.s.a.: the followers' AgentStats executable_coalitions / executable_upto3 at
//    the end of the first search (the counts of the first "coalition" event the agent printed to
//    RUN/logs/<robot>.log; for a follower that formed none, the last counts in report.json: its
//    search ran to the end), summed over the followers, less the singleton {follower} each count includes
//    (the independent parts F_A(local) and F_G(goal) of its requirement are solved by the robot
//    alone, and AgentStats counts member sets per part); 0 for a follower with no count;
//  - Feas. / Feas. n.s.a.: the team's count of the capability-only iq_feasible output (`team`);
//  - Sighted / Sighted n.s.a. (optional, --sighted): iq_feasible --sightings (or --world) of the
//    configuration: every coalition executable with the sightings of the first camera frame, all
//    alternatives, as the union over the followers (iq_feasible's `team`); Sighted sum: summed;
//  - Agent feas.: the agents' own "feasible" count (referents unchecked, limited to information
//    received), summed like Exec.
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <set>
#include <iostream>
#include <sstream>

namespace {

nlohmann::json ReadJson(const std::string& path, const char* what) {
  std::ifstream f(path);
  if (!f) throw std::runtime_error(path + ": cannot open");
  auto j = nlohmann::json::parse(f, nullptr, false);
  if (j.is_discarded() || !j.is_object()) throw std::runtime_error(path + ": not JSON (expected " + what + ")");
  return j;
}

long Num(const nlohmann::json& j, const char* key) {
  if (!j.contains(key) || !j[key].is_number()) return 0;
  return j[key].get<long>();
}

/// The counts of the first coalition event in an agent's log ("[rX] coalition {json}"), or null.
nlohmann::json FirstCoalition(const std::string& log_path) {
  std::ifstream f(log_path);
  std::string line;
  while (std::getline(f, line)) {
    const auto at = line.find("] coalition {");
    if (at == std::string::npos) continue;
    auto j = nlohmann::json::parse(line.substr(at + 12), nullptr, false);
    if (!j.is_discarded() && j.is_object()) return j;
  }
  return nullptr;
}

struct Row {
  std::string name;
  int enabled{0}, followers{0};
  long exec{0}, exec3{0}, agent_feas{0}, agent_feas3{0};
  long feas{0}, feas3{0}, feas_sum{0}, feas3_sum{0};
  long geom{-1}, geom3{-1}, geom_sum{-1}, geom3_sum{-1};
  long exec_union{-1}, exec3_union{-1};  // -1: the agents reported no member sets
};

/// Members in a set key "a,b,c,".
size_t SetSize(const std::string& key) { return static_cast<size_t>(std::count(key.begin(), key.end(), ',')); }

void Text(cv::Mat& img, const std::string& s, cv::Point p, double scale = 0.5, int thick = 1,
          cv::Scalar c = {0, 0, 0}) {
  cv::putText(img, s, p, cv::FONT_HERSHEY_SIMPLEX, scale, c, thick, cv::LINE_AA);
}

void Plot(const std::vector<Row>& rows, const std::string& path, bool with_geom) {
  const int W = 1300, H = 600, left = 80, right = 20, top = 70, bottom = 110;
  cv::Mat img(H, W, CV_8UC3, cv::Scalar(255, 255, 255));
  Text(img, "Table 7.17: executable vs feasible coalitions (log scale)", {left, 30}, 0.7, 2);
  double vmax = 1;
  for (const auto& r : rows) vmax = std::max<double>({vmax, double(r.feas_sum), double(r.exec), double(r.geom)});
  const double lmax = std::ceil(std::log10(vmax * 1.5));
  auto ypix = [&](double v) {
    const double l = v <= 0 ? 0 : std::log10(v + 1);  // log10(1 + v): 0 stays on the axis
    return top + (H - top - bottom) * (1.0 - l / lmax);
  };
  for (int e = 0; e <= static_cast<int>(lmax); ++e) {
    const double v = std::pow(10.0, e) - 1;
    const int y = static_cast<int>(ypix(v));
    cv::line(img, {left, y}, {W - right, y}, {220, 220, 220}, 1);
    Text(img, std::to_string(static_cast<long>(std::llround(std::pow(10.0, e)))), {left - 55, y + 5}, 0.45);
  }
  Text(img, "count + 1", {5, top - 10}, 0.45);
  Text(img, "Exec., Sighted: unions over the followers (Exec.: sums for runs without member sets); Feas.: sums",
       {left + 100, top - 10}, 0.42, 1, {90, 90, 90});
  struct Bar {
    const char* name;
    cv::Scalar color;
  };
  std::vector<Bar> bars{{"Exec.", {60, 60, 200}}, {"Exec. n.s.a.", {140, 140, 250}}};
  if (with_geom) bars.push_back({"Sighted (1st frame, all alternatives)", {60, 160, 60}});
  bars.push_back({"Feas. (capabilities)", {200, 100, 40}});
  bars.push_back({"Feas. n.s.a.", {240, 190, 130}});
  const int groups = static_cast<int>(rows.size());
  const double gw = double(W - left - right) / groups;
  const double bw = gw * 0.8 / bars.size();
  for (int g = 0; g < groups; ++g) {
    const Row& r = rows[g];
    // Exec. as unions over the followers when the agents reported their sets, else the sums.
    std::vector<long> v{r.exec_union >= 0 ? r.exec_union : r.exec, r.exec3_union >= 0 ? r.exec3_union : r.exec3};
    if (with_geom) v.push_back(r.geom);
    v.push_back(r.feas_sum);
    v.push_back(r.feas3_sum);
    for (size_t b = 0; b < bars.size(); ++b) {
      const int x0 = static_cast<int>(left + g * gw + gw * 0.1 + b * bw);
      const int y0 = static_cast<int>(ypix(std::max(0L, v[b])));
      cv::rectangle(img, {x0, y0}, {static_cast<int>(x0 + bw - 2), H - bottom}, bars[b].color, cv::FILLED);
      Text(img, std::to_string(v[b]), {x0 - 2, y0 - 4 - static_cast<int>(b % 2) * 11}, 0.3);
    }
    Text(img, r.name, {static_cast<int>(left + g * gw + gw * 0.35), H - bottom + 20}, 0.5);
    Text(img, std::to_string(r.enabled) + "/" + std::to_string(r.followers),
         {static_cast<int>(left + g * gw + gw * 0.3), H - bottom + 40}, 0.45, 1, {90, 90, 90});
  }
  cv::line(img, {left, H - bottom}, {W - right, H - bottom}, {0, 0, 0}, 1);
  Text(img, "configuration (followers enabled below)", {left, H - 45}, 0.5);
  int lx = left;
  for (const auto& b : bars) {
    cv::rectangle(img, {lx, H - 22}, {lx + 14, H - 8}, b.color, cv::FILLED);
    Text(img, b.name, {lx + 18, H - 10}, 0.42);
    lx += 32 + static_cast<int>(std::string(b.name).size()) * 7;
  }
  if (!cv::imwrite(path, img)) throw std::runtime_error(path + ": cannot write PNG");
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> runs, geometric;
  std::string feasible, out = ".";
  CLI::App app{
      "iq_table7_17_summary: Table 7.17 (executable vs feasible coalitions) from iq_run reports of\n"
      "config/scenarios/table7_17_N.yaml and iq_feasible outputs; writes DIR/table7_17.csv,\n"
      "DIR/table7_17_table.md and DIR/table7_17.png."};
  app.add_option("runs", runs, "iq_run output directories (each with report.json), in configuration order")
      ->required();
  app.add_option("--feasible", feasible, "iq_feasible JSON of the team (capabilities only)")->required();
  app.add_option("--sighted", geometric,
                 "iq_feasible --sightings/--world JSON per configuration (same order as runs)");
  app.add_option("--out", out, "output directory")->capture_default_str();
  CLI11_PARSE(app, argc, argv);
  try {
    if (!geometric.empty() && geometric.size() != runs.size())
      throw std::runtime_error("--sighted needs one file per run (" + std::to_string(runs.size()) + "), got " +
                               std::to_string(geometric.size()));
    const auto feas = ReadJson(feasible, "iq_feasible output");
    if (!feas.contains("team") || !feas["team"].is_object())
      throw std::runtime_error(feasible + ": no 'team' object (not an iq_feasible output)");
    std::vector<Row> rows;
    for (size_t i = 0; i < runs.size(); ++i) {
      const std::string path = runs[i] + "/report.json";
      const auto r = ReadJson(path, "iq_run report");
      if (!r.contains("tasks") || !r.contains("followers"))
        throw std::runtime_error(path + ": no 'tasks'/'followers' (not an iq_run report)");
      Row row;
      row.name = std::to_string(i + 1);
      for (const auto& t : r["tasks"]) {
        ++row.followers;
        if (t.contains("coalitions") && !t["coalitions"].empty()) ++row.enabled;
      }
      std::set<std::string> exec_sets;
      bool have_sets = true;
      for (const auto& [id, f] : r["followers"].items()) {
        // At the first coalition if there was one; less the singleton {follower} (see the header).
        const auto first = FirstCoalition(runs[i] + "/logs/" + id + ".log");
        const nlohmann::json* sets = nullptr;
        if (first.is_object() && first.contains("executable_sets")) sets = &first["executable_sets"];
        else if (f.contains("executable_sets")) sets = &f["executable_sets"];
        if (!sets || !sets->is_array()) {
          // A follower that counted nothing reports no sets and adds nothing to the union.
          if (Num(first.is_object() ? first : f, first.is_object() ? "executable" : "executable_coalitions") > 0)
            have_sets = false;
        } else {
          for (const auto& k : *sets)
            if (k.is_string() && SetSize(k.get<std::string>()) >= 2) exec_sets.insert(k.get<std::string>());
        }
        if (first.is_object()) {
          row.exec += std::max(0L, Num(first, "executable") - 1);
          row.exec3 += std::max(0L, Num(first, "executable_upto3") - 1);
          row.agent_feas += std::max(0L, Num(first, "feasible") - 1);
          row.agent_feas3 += std::max(0L, Num(first, "feasible_upto3") - 1);
        } else {
          row.exec += std::max(0L, Num(f, "executable_coalitions") - 1);
          row.exec3 += std::max(0L, Num(f, "executable_upto3_coalitions") - 1);
          row.agent_feas += std::max(0L, Num(f, "feasible_coalitions") - 1);
          row.agent_feas3 += std::max(0L, Num(f, "feasible_upto3_coalitions") - 1);
        }
      }
      if (have_sets) {
        row.exec_union = static_cast<long>(exec_sets.size());
        row.exec3_union = static_cast<long>(
            std::count_if(exec_sets.begin(), exec_sets.end(), [](const std::string& k) { return SetSize(k) <= 3; }));
      }
      row.feas = Num(feas["team"], "feasible_coalitions");
      row.feas3 = Num(feas["team"], "feasible_upto3_coalitions");
      row.feas_sum = Num(feas["team"], "sum_over_followers");
      row.feas3_sum = Num(feas["team"], "sum_over_followers_upto3");
      if (!geometric.empty()) {
        const auto g = ReadJson(geometric[i], "iq_feasible --sightings output");
        if (!g.contains("team")) throw std::runtime_error(geometric[i] + ": no 'team' object");
        row.geom = Num(g["team"], "feasible_coalitions");
        row.geom3 = Num(g["team"], "feasible_upto3_coalitions");
        row.geom_sum = Num(g["team"], "sum_over_followers");
        row.geom3_sum = Num(g["team"], "sum_over_followers_upto3");
      }
      rows.push_back(row);
    }
    const bool with_geom = !geometric.empty();
    std::ofstream csv(out + "/table7_17.csv");
    if (!csv) throw std::runtime_error(out + "/table7_17.csv: cannot write");
    csv << "conf,followers_enabled,followers,exec,feas,exec_nsa,feas_nsa,exec_sum,exec_nsa_sum,sighted,sighted_nsa,"
           "sighted_sum,sighted_nsa_sum,agent_feas,agent_feas_nsa,feas_sum,feas_nsa_sum\n";
    auto na = [](long v) { return v < 0 ? std::string("n/a") : std::to_string(v); };
    std::ostringstream md;
    md << "| Conf. | Foll. Enab. | Exec. | Feas. | Exec. n.s.a. | Feas. n.s.a. | Exec. sum | Exec. n.s.a. sum |"
       << (with_geom ? " Sighted | Sighted n.s.a. | Sighted sum | Sighted n.s.a. sum |" : "")
       << " Feas. sum | Feas. n.s.a. sum | agent feas. | agent feas. n.s.a. |\n";
    md << "| --- | --- | --- | --- | --- | --- | --- | --- |" << (with_geom ? " --- | --- | --- | --- |" : "")
       << " --- | --- | --- | --- |\n";
    for (const auto& r : rows) {
      csv << r.name << "," << r.enabled << "," << r.followers << "," << r.exec_union << "," << r.feas << ","
          << r.exec3_union << "," << r.feas3 << "," << r.exec << "," << r.exec3 << "," << r.geom << "," << r.geom3
          << "," << r.geom_sum << "," << r.geom3_sum << "," << r.agent_feas << "," << r.agent_feas3 << ","
          << r.feas_sum << "," << r.feas3_sum << "\n";
      md << "| " << r.name << " | " << r.enabled << "/" << r.followers << " | " << na(r.exec_union) << " | " << r.feas
         << " | " << na(r.exec3_union) << " | " << r.feas3 << " | " << r.exec << " | " << r.exec3 << " |";
      if (with_geom) md << " " << r.geom << " | " << r.geom3 << " | " << r.geom_sum << " | " << r.geom3_sum << " |";
      md << " " << r.feas_sum << " | " << r.feas3_sum << " | " << r.agent_feas << " | " << r.agent_feas3 << " |\n";
    }
    std::ofstream mdf(out + "/table7_17_table.md");
    if (!mdf) throw std::runtime_error(out + "/table7_17_table.md: cannot write");
    mdf << md.str();
    std::cout << md.str();
    Plot(rows, out + "/table7_17.png", with_geom);
  } catch (const std::exception& e) {
    std::cerr << "iq_table7_17_summary: " << e.what() << "\n";
    return 2;
  }
  return 0;
}
