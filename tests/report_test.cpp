// `flotsam validate --all`: the walk over a cases folder and its report (index.html, report.md).
#include "flotsam/run/report.hpp"

#include <gtest/gtest.h>

#include <regex>

#include "case_runner.hpp"

namespace flotsam {
namespace {

using namespace testing_cases;

void write_file(const fs::path& file, const std::string& text) {
  fs::create_directories(file.parent_path());
  std::ofstream(file) << text;
}

// The shipped hydrostatic scene with its validation line taken out (or a key misspelt).
std::string hydrostatic_scene(bool with_validation, bool misspelt = false) {
  std::istringstream in(read(kSource / "cases/hydrostatic-2d/scene.yaml"));
  std::string out;
  for (std::string line; std::getline(in, line);) {
    if (!with_validation && line.rfind("validation:", 0) == 0) continue;
    if (line.rfind("name:", 0) == 0) line = "name: still-water-unscored";
    if (misspelt)
      line = std::regex_replace(line, std::regex("artificial_viscosity"), "artificial_viscosty");
    out += line + "\n";
  }
  return out;
}

std::vector<std::string> matches(const std::string& text, const std::string& pattern) {
  std::vector<std::string> out;
  const std::regex re(pattern);
  for (auto it = std::sregex_iterator(text.begin(), text.end(), re); it != std::sregex_iterator();
       ++it)
    out.push_back((*it)[1].str());
  return out;
}

TEST(Report, EscapesTextAndReadsTheFirstParagraph) {
  EXPECT_EQ(html_escape("a<b & \"c\">"), "a&lt;b &amp; &quot;c&quot;&gt;");
  EXPECT_EQ(markdown_cell("a|b\nc"), "a\\|b c");
  EXPECT_EQ(url_path("dx-0.02/a b.png"), "dx-0.02/a%20b.png");
  const fs::path readme = fresh_dir("report-readme") / "README.md";
  write_file(readme, "# title\n\n**Shows** one\nthing.\n\nSecond paragraph.\n");
  EXPECT_EQ(first_paragraph(readme), "**Shows** one thing.");
  EXPECT_EQ(first_paragraph(readme.parent_path() / "missing.md"), "");
}

// Three cases: a copy of hydrostatic-2d (its coarsest level runs in about a second), a scene
// without a validation section, and a scene that does not read. The broken one is reported as
// failed (exit 2) while the others still run.
TEST(Report, ValidateAllWritesAReportOfEveryCase) {
  const fs::path root = fresh_dir("report");
  const fs::path cases = root / "cases", out = root / "out";
  fs::create_directories(cases);
  fs::copy(kSource / "cases/hydrostatic-2d", cases / "hydrostatic-2d", fs::copy_options::recursive);
  write_file(cases / "group/unscored/scene.yaml", hydrostatic_scene(false));
  write_file(cases / "group/unscored/README.md",
             "# unscored\n\nStill water <kept> & never scored.\n\nMore.\n");
  write_file(cases / "broken/scene.yaml", hydrostatic_scene(true, true));

  std::string err;
  const int code = run_flotsam("validate --all " + cases.string() + " -o " + out.string() +
                                   " --levels 1 --threads 2 --quiet",
                               &err);
  EXPECT_EQ(code, 2) << err;  // the broken scene is bad input; the walk went on regardless
  ASSERT_TRUE(fs::is_regular_file(out / "index.html")) << err;
  ASSERT_TRUE(fs::is_regular_file(out / "report.md")) << err;
  const std::string html = read(out / "index.html"), md = read(out / "report.md");

  for (const std::string& page : {html, md}) {
    EXPECT_NE(page.find("hydrostatic-2d"), std::string::npos);
    EXPECT_NE(page.find("group/unscored"), std::string::npos);
    EXPECT_NE(page.find("still-water-unscored"), std::string::npos);  // the scene's name
    EXPECT_NE(page.find("no validation section"), std::string::npos);
    EXPECT_NE(page.find("broken"), std::string::npos);
    EXPECT_NE(page.find("input error"), std::string::npos);
    EXPECT_NE(page.find("artificial_viscosty"), std::string::npos);  // the failure's message
    EXPECT_NE(page.find("3 of 3 cases finished"), std::string::npos);
  }
  EXPECT_NE(html.find("Still water &lt;kept&gt; &amp; never scored."), std::string::npos);
  EXPECT_EQ(html.find("<kept>"), std::string::npos);

  // Every row of the case's validation.csv is in both tables; one level (dx = 0.02) was run.
  std::istringstream csv(read(out / "hydrostatic-2d/validation.csv"));
  std::string line;
  std::getline(csv, line);
  int rows = 0;
  while (std::getline(csv, line)) {
    std::string html_row = "<tr>", md_row = "|";
    std::stringstream cells(line);
    for (std::string cell; std::getline(cells, cell, ',');) {
      md_row += " " + cell + " |";
      html_row +=
          (cell.find_first_not_of("0123456789.e-+") == std::string::npos ? "<td class=\"num\">"
                                                                         : "<td>") +
          cell + "</td>";
    }
    EXPECT_NE(md.find(md_row), std::string::npos) << md_row;
    EXPECT_NE(html.find(html_row), std::string::npos) << html_row;
    EXPECT_NE(line.find(",0.02,"), std::string::npos) << line;
    ++rows;
  }
  EXPECT_EQ(rows, 2);  // pressure-rms and max-speed

  // The linked images are files in the folder (relative links, so it can be copied).
  const auto html_images = matches(html, "<img src=\"([^\"]+)\"");
  const auto md_images = matches(md, "!\\[[^\\]]*\\]\\(([^)]+)\\)");
  EXPECT_EQ(html_images, md_images);
  for (const std::string& image : html_images)
    EXPECT_TRUE(fs::is_regular_file(out / image)) << image;
  if (std::system("command -v gnuplot >/dev/null 2>&1") == 0) {
    const std::vector<std::string> expected = {"hydrostatic-2d/error_vs_runtime.png",
                                               "hydrostatic-2d/dx-0.02/pressure.png"};
    EXPECT_EQ(html_images, expected);
  }
}

}  // namespace
}  // namespace flotsam
