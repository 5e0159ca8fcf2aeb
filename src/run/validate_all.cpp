#include "flotsam/run/validate_all.hpp"

#include <algorithm>
#include <chrono>
#include <iostream>

#include "flotsam/core/errors.hpp"
#include "flotsam/io/scene.hpp"
#include "flotsam/run/report.hpp"

namespace flotsam {
namespace fs = std::filesystem;
namespace {

bool same_folder(const fs::path& a, const fs::path& b) {
  return fs::weakly_canonical(a) == fs::weakly_canonical(b);
}

// Folders holding a scene.yaml, sorted by their path relative to root. Hidden folders and the
// output folder (when it lies inside root) are not searched.
std::vector<fs::path> find_case_folders(const fs::path& root, const fs::path& out_dir) {
  std::vector<fs::path> found;
  if (fs::is_regular_file(root / "scene.yaml")) found.push_back(root);
  for (auto it =
           fs::recursive_directory_iterator(root, fs::directory_options::skip_permission_denied);
       it != fs::recursive_directory_iterator(); ++it) {
    if (!it->is_directory()) continue;
    const fs::path& dir = it->path();
    if (dir.filename().string().starts_with(".") || same_folder(dir, out_dir)) {
      it.disable_recursion_pending();
      continue;
    }
    if (fs::is_regular_file(dir / "scene.yaml")) found.push_back(dir);
  }
  std::sort(found.begin(), found.end(), [&](const fs::path& a, const fs::path& b) {
    return fs::relative(a, root).generic_string() < fs::relative(b, root).generic_string();
  });
  return found;
}

// The case's name in the report and its folder under OUT_DIR; CASES_DIR itself a case gets its
// own folder name rather than "." (which would be OUT_DIR itself).
std::string case_path(const fs::path& dir, const fs::path& root) {
  const std::string relative = fs::relative(dir, root).generic_string();
  if (relative != "." && !relative.empty()) return relative;
  const std::string name = fs::weakly_canonical(root).filename().string();
  return name.empty() ? "case" : name;
}

void remove_previous_outputs(const fs::path& case_out) {
  if (!fs::is_directory(case_out)) return;
  for (const auto& entry : fs::directory_iterator(case_out)) {
    const std::string name = entry.path().filename().string();
    const bool from_validate = name == "validation.csv" || name.starts_with("error_vs_runtime.") ||
                               (entry.is_directory() && name.starts_with("dx-"));
    if (from_validate) fs::remove_all(entry.path());
  }
}

// Runs one case, filling in its status and message; the caller times it.
void run_case(const fs::path& dir, const ValidateAllOptions& options, CaseEntry& entry) {
  try {
    const Scene scene = load_scene(dir / "scene.yaml", options.validate.overrides);
    entry.scene_name = scene.name;
    if (!scene.validation) {
      entry.status = CaseStatus::no_validation;
      return;
    }
    ValidateOptions validate = options.validate;
    validate.run.out_dir = options.validate.run.out_dir / entry.path;
    const ValidateOutcome outcome = validate_case(dir, validate);
    entry.status = outcome.exit_code == 0 ? CaseStatus::ok : CaseStatus::unstable;
    entry.message = outcome.message;
  } catch (const InputError& e) {
    entry.status = CaseStatus::input_error;
    entry.message = e.what();
  } catch (const UnstableRun& e) {
    entry.status = CaseStatus::unstable;
    entry.message = e.what();
  } catch (const std::exception& e) {
    entry.status = CaseStatus::internal_error;
    entry.message = e.what();
  }
}

int exit_code_of(const std::vector<CaseEntry>& cases) {
  auto any = [&](CaseStatus s) {
    return std::any_of(cases.begin(), cases.end(),
                       [&](const CaseEntry& c) { return c.status == s; });
  };
  if (any(CaseStatus::internal_error)) return 1;
  if (any(CaseStatus::input_error)) return 2;
  if (any(CaseStatus::unstable)) return 3;
  return 0;
}

}  // namespace

int validate_all(const fs::path& cases_dir, const ValidateAllOptions& options) {
  const fs::path& out_dir = options.validate.run.out_dir;
  if (!fs::is_directory(cases_dir))
    throw InputError("validate --all: " + cases_dir.string() + " is no folder");
  if (same_folder(cases_dir, out_dir))
    throw InputError("validate --all: the output folder " + out_dir.string() +
                     " is the cases folder; name another with -o");
  const std::vector<fs::path> dirs = find_case_folders(cases_dir, out_dir);
  std::vector<CaseEntry> cases(dirs.size());
  for (std::size_t i = 0; i < dirs.size(); ++i) {
    cases[i].path = case_path(dirs[i], cases_dir);
    cases[i].about = first_paragraph(dirs[i] / "README.md");
  }
  const ReportHeader header = describe_this_run(options.validate.run.threads, options.command_line);
  write_report(out_dir, header, cases);
  for (std::size_t i = 0; i < dirs.size(); ++i) {
    CaseEntry& entry = cases[i];
    std::cerr << "validate --all [" << i + 1 << "/" << dirs.size() << "] " << entry.path
              << std::endl;
    remove_previous_outputs(out_dir / entry.path);
    entry.status = CaseStatus::running;
    write_report(out_dir, header, cases);
    const auto start = std::chrono::steady_clock::now();
    run_case(dirs[i], options, entry);
    entry.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::cerr << "  " << entry.path << ": " << status_text(entry.status)
              << (entry.message.empty() ? "" : ": " + entry.message) << std::endl;
    write_report(out_dir, header, cases);
  }
  int failed = 0;
  for (const CaseEntry& c : cases) failed += is_failure(c.status) ? 1 : 0;
  std::cerr << "validate --all: " << dirs.size() << " cases, " << failed << " failed; report in "
            << (out_dir / "index.html").string() << " and " << (out_dir / "report.md").string()
            << std::endl;
  return exit_code_of(cases);
}

}  // namespace flotsam
