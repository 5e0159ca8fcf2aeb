// The validation report of `flotsam validate --all CASES_DIR -o OUT_DIR`: OUT_DIR/index.html and
// OUT_DIR/report.md, rewritten after every case so that a long walk can be watched (and a killed
// one still leaves a report of what it finished).
//
// Why it is built this way:
//  - The report reads back what `validate` already writes (OUT_DIR/<case>/validation.csv, the
//    error_vs_runtime.png and the dx-*/ *.png plots) instead of being handed numbers: the page
//    shows exactly the files that a reader of the folder finds, and the report code needs nothing
//    from the solver.
//  - index.html is one static file, CSS inline, no JavaScript, every image by a relative link, so
//    the OUT_DIR folder can be copied or served anywhere and still opens. report.md carries the
//    same tables for a repository or an issue.
//  - Text taken from files (READMEs, scene names, messages, CSV cells) is escaped for HTML, and
//    for Markdown tables its '|' and newlines, so a case cannot break the page.
//  - The header names what made the numbers: the version, the git commit the build was configured
//    from (`git describe --always --dirty` at CMake configure time, "unknown" without git), the
//    machine's CPU, its logical cores and the threads used, and the command line.
#pragma once
#include <filesystem>
#include <string>
#include <vector>

namespace flotsam {

enum class CaseStatus {
  pending,
  running,
  ok,
  unstable,
  input_error,
  internal_error,
  no_validation
};

// "ok", "unstable", "input error", ... as the report shows it.
const char* status_text(CaseStatus status);
bool is_failure(CaseStatus status);

// One case of the walk, as the walk knows it; its results are read from its output folder.
struct CaseEntry {
  std::string path;        // relative to CASES_DIR, '/'-separated; also its folder under OUT_DIR
  std::string scene_name;  // empty when the scene could not be read
  std::string about;       // the first paragraph of the case's README.md (empty if none)
  CaseStatus status = CaseStatus::pending;
  std::string message;  // why it failed, or "no validation section"
  double wall_s = 0.0;  // the whole case: every resolution, the metrics and the plots
};

// What made the numbers (see the top of this file).
struct ReportHeader {
  std::string version;
  std::string commit;
  std::string started;  // local date and time the walk began
  std::string cpu;      // "model name" of /proc/cpuinfo, or "unknown"
  int logical_cores = 0;
  int threads = 0;  // OpenMP threads of the runs
  std::string command;
};

// The header for this process; threads 0 means OpenMP's default.
ReportHeader describe_this_run(int threads, const std::string& command);

// The first paragraph of a README.md that is not a heading, its lines joined; "" without one.
std::string first_paragraph(const std::filesystem::path& readme);

// What the report shows of one case, read back from OUT_DIR/<path>/.
struct CaseResults {
  std::vector<std::vector<std::string>> validation_rows;  // validation.csv without its header
  std::vector<std::string> validation_header;
  int levels_run = 0;                                      // distinct dx in validation.csv
  std::vector<std::pair<std::string, double>> best_error;  // per metric, the smallest finite
  std::string error_plot;                                  // relative to OUT_DIR; "" if none
  std::vector<std::pair<std::string, std::vector<std::string>>> run_plots;  // dx, its PNGs
};

CaseResults read_case_results(const std::filesystem::path& out_dir, const CaseEntry& entry);

std::string report_html(const ReportHeader& header, const std::vector<CaseEntry>& cases,
                        const std::vector<CaseResults>& results);
std::string report_markdown(const ReportHeader& header, const std::vector<CaseEntry>& cases,
                            const std::vector<CaseResults>& results);

// Reads every case's results and writes out_dir/index.html and out_dir/report.md, each
// atomically (a reader never sees half a page).
void write_report(const std::filesystem::path& out_dir, const ReportHeader& header,
                  const std::vector<CaseEntry>& cases);

// Small text helpers shared by the two writers.
std::string html_escape(const std::string& text);
std::string markdown_cell(const std::string& text);
std::string url_path(const std::string& relative_path);    // percent-encodes what a URL cannot hold
std::string short_number(double value);                    // 4 significant digits
std::string best_errors_text(const CaseResults& results);  // "metric 0.0123, metric 0.456"

}  // namespace flotsam
