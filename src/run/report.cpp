#include "flotsam/run/report.hpp"

#include <omp.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <ctime>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <thread>

#include "flotsam/git_commit.hpp"
#include "flotsam/io/summary_json.hpp"
#include "flotsam/run/runner.hpp"

namespace flotsam {
namespace fs = std::filesystem;

const char* status_text(CaseStatus status) {
  switch (status) {
    case CaseStatus::pending:
      return "pending";
    case CaseStatus::running:
      return "running";
    case CaseStatus::ok:
      return "ok";
    case CaseStatus::unstable:
      return "unstable";
    case CaseStatus::input_error:
      return "input error";
    case CaseStatus::internal_error:
      return "internal error";
    case CaseStatus::no_validation:
      return "no validation section";
  }
  return "unknown";
}

bool is_failure(CaseStatus status) {
  return status == CaseStatus::unstable || status == CaseStatus::input_error ||
         status == CaseStatus::internal_error;
}

namespace {

std::string cpu_model() {
  std::ifstream in("/proc/cpuinfo");
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("model name", 0) != 0) continue;
    const auto colon = line.find(':');
    if (colon == std::string::npos) continue;
    const auto start = line.find_first_not_of(" \t", colon + 1);
    return start == std::string::npos ? "unknown" : line.substr(start);
  }
  return "unknown";
}

std::string local_time_now() {
  const std::time_t now = std::time(nullptr);
  std::tm local{};
  localtime_r(&now, &local);
  char text[64];
  std::strftime(text, sizeof text, "%Y-%m-%d %H:%M:%S %Z", &local);
  return text;
}

std::vector<std::string> split_csv_line(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream in(line);
  for (std::string cell; std::getline(in, cell, ',');) cells.push_back(cell);
  return cells;
}

std::vector<std::string> pngs_in(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& f : fs::directory_iterator(dir))
    if (f.is_regular_file() && f.path().extension() == ".png")
      names.push_back(f.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

// dx-* folders, coarse to fine like validation.dx (a name that is no number goes last).
std::vector<fs::path> run_folders(const fs::path& case_out) {
  std::vector<std::pair<double, fs::path>> found;
  for (const auto& d : fs::directory_iterator(case_out)) {
    const std::string name = d.path().filename().string();
    if (!d.is_directory() || name.rfind("dx-", 0) != 0) continue;
    double dx = -1.0;
    try {
      dx = std::stod(name.substr(3));
    } catch (const std::exception&) {
    }
    found.emplace_back(dx, d.path());
  }
  std::sort(found.begin(), found.end(), [](const auto& a, const auto& b) {
    return a.first != b.first ? a.first > b.first : a.second < b.second;
  });
  std::vector<fs::path> out;
  for (const auto& f : found) out.push_back(f.second);
  return out;
}

}  // namespace

ReportHeader describe_this_run(int threads, const std::string& command) {
  ReportHeader h;
  h.version = flotsam_version();
  h.commit = FLOTSAM_GIT_COMMIT;
  h.started = local_time_now();
  h.cpu = cpu_model();
  h.logical_cores = static_cast<int>(std::thread::hardware_concurrency());
  h.threads = threads > 0 ? threads : omp_get_max_threads();
  h.command = command;
  return h;
}

std::string first_paragraph(const fs::path& readme) {
  std::ifstream in(readme);
  std::string paragraph;
  for (std::string line; std::getline(in, line);) {
    const auto start = line.find_first_not_of(" \t\r");
    if (start == std::string::npos) {  // a blank line ends a paragraph already begun
      if (!paragraph.empty()) break;
      continue;
    }
    if (line[start] == '#') {  // headings name the case; the paragraph says what it shows
      if (!paragraph.empty()) break;
      continue;
    }
    const auto end = line.find_last_not_of(" \t\r");
    paragraph += (paragraph.empty() ? "" : " ") + line.substr(start, end - start + 1);
  }
  return paragraph;
}

CaseResults read_case_results(const fs::path& out_dir, const CaseEntry& entry) {
  CaseResults r;
  const fs::path case_out = out_dir / entry.path;
  std::ifstream csv(case_out / "validation.csv");
  std::string line;
  if (std::getline(csv, line)) r.validation_header = split_csv_line(line);
  std::set<std::string> dxs;
  std::map<std::string, double> best;
  std::vector<std::string> metric_order;
  while (std::getline(csv, line)) {
    if (line.empty()) continue;
    std::vector<std::string> row = split_csv_line(line);
    if (row.size() >= 2) dxs.insert(row[1]);
    if (row.size() >= 7) {
      double error = NAN;
      try {
        error = std::stod(row[6]);
      } catch (const std::exception&) {
      }
      const std::string& metric = row[5];
      if (!best.count(metric)) metric_order.push_back(metric);
      double& b = best.try_emplace(metric, NAN).first->second;
      if (std::isfinite(error) && (std::isnan(b) || error < b)) b = error;
    }
    r.validation_rows.push_back(std::move(row));
  }
  r.levels_run = static_cast<int>(dxs.size());
  for (const std::string& m : metric_order)  // a metric never scored (unstable runs) is left out
    if (std::isfinite(best[m])) r.best_error.emplace_back(m, best[m]);
  if (!fs::is_directory(case_out)) return r;
  if (fs::is_regular_file(case_out / "error_vs_runtime.png"))
    r.error_plot = entry.path + "/error_vs_runtime.png";
  for (const fs::path& run : run_folders(case_out)) {
    std::vector<std::string> plots;
    for (const std::string& png : pngs_in(run))
      plots.push_back(entry.path + "/" + run.filename().string() + "/" + png);
    r.run_plots.emplace_back(run.filename().string().substr(3), std::move(plots));
  }
  return r;
}

void write_report(const fs::path& out_dir, const ReportHeader& header,
                  const std::vector<CaseEntry>& cases) {
  std::vector<CaseResults> results;
  for (const CaseEntry& c : cases) results.push_back(read_case_results(out_dir, c));
  fs::create_directories(out_dir);
  write_text_atomically(out_dir / "index.html", report_html(header, cases, results));
  write_text_atomically(out_dir / "report.md", report_markdown(header, cases, results));
}

std::string html_escape(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&#39;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

std::string markdown_cell(const std::string& text) {
  std::string out;
  for (char c : text) {
    if (c == '|')
      out += "\\|";
    else if (c == '\n' || c == '\r')
      out += ' ';
    else
      out += c;
  }
  return out;
}

std::string url_path(const std::string& relative_path) {
  static const char* hex = "0123456789ABCDEF";
  std::string out;
  for (unsigned char c : relative_path) {
    const bool plain = std::isalnum(c) || c == '/' || c == '-' || c == '_' || c == '.' || c == '~';
    if (plain) {
      out += static_cast<char>(c);
    } else {
      out += '%';
      out += hex[c >> 4];
      out += hex[c & 15];
    }
  }
  return out;
}

std::string short_number(double value) {
  if (!std::isfinite(value)) return "nan";
  std::ostringstream s;
  s.precision(4);
  s << value;
  return s.str();
}

std::string best_errors_text(const CaseResults& results) {
  std::string out;
  for (const auto& [metric, error] : results.best_error)
    out += (out.empty() ? "" : ", ") + metric + " " + short_number(error);
  return out;
}

}  // namespace flotsam
