#include "flotsam/io/fields_reader.hpp"

#include <H5Cpp.h>

#include <algorithm>
#include <cstdio>
#include <stdexcept>
#include <string>

namespace flotsam {
namespace {

std::vector<std::string> frame_names(const H5::H5File& file) {
  H5::Group frames = file.openGroup("/frames");
  std::vector<std::string> names;
  for (hsize_t i = 0; i < frames.getNumObjs(); ++i) names.push_back(frames.getObjnameByIdx(i));
  std::sort(names.begin(), names.end());
  return names;
}

template <class T>
std::vector<T> read_all(const H5::Group& g, const char* name, const H5::PredType& type) {
  H5::DataSet d = g.openDataSet(name);
  const hssize_t n = d.getSpace().getSimpleExtentNpoints();
  std::vector<T> out(static_cast<std::size_t>(n));
  if (n > 0) d.read(out.data(), type);
  return out;
}

std::vector<Vec3> as_vectors(const std::vector<double>& flat) {
  std::vector<Vec3> out(flat.size() / 3);
  for (std::size_t i = 0; i < out.size(); ++i) out[i] = {flat[3 * i], flat[3 * i + 1], flat[3 * i + 2]};
  return out;
}

}  // namespace

int count_frames(const std::filesystem::path& h5) {
  try {
    H5::Exception::dontPrint();
    H5::H5File file(h5.string(), H5F_ACC_RDONLY);
    return static_cast<int>(frame_names(file).size());
  } catch (const H5::Exception& e) {
    throw std::runtime_error("cannot read " + h5.string() + ": " + e.getDetailMsg());
  }
}

LoadedFrame load_frame(const std::filesystem::path& h5, int index) {
  try {
    H5::Exception::dontPrint();
    H5::H5File file(h5.string(), H5F_ACC_RDONLY);
    const std::vector<std::string> names = frame_names(file);
    const int n = static_cast<int>(names.size());
    const int k = index < 0 ? n + index : index;
    if (k < 0 || k >= n)
      throw std::runtime_error(h5.string() + " has " + std::to_string(n) + " frames, not frame " +
                               std::to_string(index));
    H5::Group g = file.openGroup("/frames/" + names[k]);
    LoadedFrame f;
    g.openAttribute("time").read(H5::PredType::NATIVE_DOUBLE, &f.time);
    f.position = as_vectors(read_all<double>(g, "position", H5::PredType::NATIVE_DOUBLE));
    f.velocity = as_vectors(read_all<double>(g, "velocity", H5::PredType::NATIVE_DOUBLE));
    f.density = read_all<double>(g, "density", H5::PredType::NATIVE_DOUBLE);
    f.pressure = read_all<double>(g, "pressure", H5::PredType::NATIVE_DOUBLE);
    f.kind = read_all<std::int8_t>(g, "kind", H5::PredType::NATIVE_INT8);
    return f;
  } catch (const H5::Exception& e) {
    throw std::runtime_error("cannot read " + h5.string() + ": " + e.getDetailMsg());
  }
}

}  // namespace flotsam
