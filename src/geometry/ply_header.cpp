// The PLY header grammar (Turk, "The PLY polygon file format", 1994; as assimp reads it).
#include "flotsam/geometry/ply_header.hpp"

#include <algorithm>
#include <cctype>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace flotsam {
namespace {

constexpr std::size_t kMostHeaderBytes = 1 << 20;  // headers are a few hundred bytes

const std::vector<std::string> kScalarTypes = {
    "char", "uchar", "short", "ushort", "int",   "uint",   "float",   "double",
    "int8", "uint8", "int16", "uint16", "int32", "uint32", "float32", "float64"};

bool is_scalar_type(const std::string& word) {
  return std::find(kScalarTypes.begin(), kScalarTypes.end(), word) != kScalarTypes.end();
}

bool is_count(const std::string& word) {
  return !word.empty() && word.size() < 11 &&
         std::all_of(word.begin(), word.end(), [](unsigned char c) { return std::isdigit(c); });
}

std::vector<std::string> words_of(const std::string& line) {
  std::istringstream in(line);
  std::vector<std::string> words;
  for (std::string w; in >> w;) words.push_back(w);
  return words;
}

// What is wrong with one header line after the format line ("" when nothing), given whether an
// element came before it.
std::string fault_of(const std::vector<std::string>& w, bool after_element) {
  if (w.empty()) return "an empty line";
  if (w[0] == "comment" || w[0] == "obj_info") return "";
  if (w[0] == "element")
    return w.size() == 3 && is_count(w[2]) ? "" : "an element line is 'element <name> <count>'";
  if (w[0] == "property") {
    if (!after_element) return "a property before any element";
    if (w.size() == 3 && is_scalar_type(w[1])) return "";
    if (w.size() == 5 && w[1] == "list" && is_scalar_type(w[2]) && is_scalar_type(w[3])) return "";
    return "a property line is 'property <type> <name>' or "
           "'property list <count type> <item type> <name>'";
  }
  return "not a header keyword (comment, obj_info, element, property, end_header)";
}

}  // namespace

bool looks_like_ply(const std::filesystem::path& file) {
  std::string extension = file.extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return std::tolower(c); });
  if (extension == ".ply") return true;
  char start[3] = {};
  std::ifstream(file, std::ios::binary).read(start, 3);
  return std::string(start, 3) == "ply";
}

void check_ply_header(const std::filesystem::path& file, const SourceLocation& where) {
  std::ifstream in(file, std::ios::binary);
  std::size_t bytes = 0;
  int number = 0;
  bool after_element = false;
  auto fail = [&](const std::string& what) {
    throw InputError(where, "mesh file '" + file.string() + "' is not a valid PLY file: line " +
                                std::to_string(number) + " of its header: " + what +
                                "; check that the file is complete and not damaged");
  };
  for (std::string line; std::getline(in, line);) {
    ++number;
    bytes += line.size() + 1;
    if (bytes > kMostHeaderBytes) fail("no 'end_header' in its first megabyte");
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (!std::all_of(line.begin(), line.end(),
                     [](unsigned char c) { return c == '\t' || (c >= 32 && c < 127); }))
      fail("a character that is not printable text");
    const std::vector<std::string> w = words_of(line);
    if (number == 1) {
      if (w.size() != 1 || w[0] != "ply") fail("the first line must be 'ply'");
      continue;
    }
    if (number == 2) {
      if (w.size() != 3 || w[0] != "format" ||
          (w[1] != "ascii" && w[1] != "binary_little_endian" && w[1] != "binary_big_endian"))
        fail("the second line must be 'format ascii|binary_little_endian|binary_big_endian 1.0'");
      continue;
    }
    if (w.size() == 1 && w[0] == "end_header") return;
    if (const std::string fault = fault_of(w, after_element); !fault.empty()) fail(fault);
    after_element = after_element || w[0] == "element";
  }
  ++number;
  fail("the file ends before 'end_header'");
}

}  // namespace flotsam
