#include "flotsam/io/checkpoint_h5.hpp"

#include <H5Cpp.h>

#include <system_error>

#include "flotsam/core/errors.hpp"

namespace flotsam {
namespace {

const char* kMagic = "flotsam checkpoint 1";

void write_string(H5::H5File& file, const char* name, const std::string& value) {
  const H5::StrType type(H5::PredType::C_S1, value.size() + 1);
  H5::Attribute a = file.createAttribute(name, type, H5::DataSpace(H5S_SCALAR));
  a.write(type, value.c_str());
}

std::string read_string(const H5::H5File& file, const char* name) {
  if (!file.attrExists(name)) return "";
  const H5::Attribute a = file.openAttribute(name);
  std::string value;
  a.read(a.getStrType(), value);
  return value;
}

template <class T>
void write_array(H5::H5File& file, const std::string& name, const std::vector<T>& values,
                 const H5::PredType& file_type, const H5::PredType& mem_type) {
  const hsize_t n = values.size();
  H5::DataSet set = file.createDataSet(name, file_type, H5::DataSpace(1, &n));
  if (n > 0) set.write(values.data(), mem_type);
}

template <class T>
std::vector<T> read_array(const H5::DataSet& set, const H5::PredType& mem_type) {
  hsize_t n = 0;
  set.getSpace().getSimpleExtentDims(&n);
  std::vector<T> values(n);
  if (n > 0) set.read(values.data(), mem_type);
  return values;
}

InputError bad(const std::filesystem::path& file, const std::string& what) {
  return InputError(SourceLocation{file.string(), 0, 0, ""}, what);
}

constexpr char kWhatToGive[] = "give the checkpoint.h5 of an earlier run's output directory";

// The array `name` of `arrays`, checked for presence and size (0: any).
template <class T>
const std::vector<T>& checked(const std::map<std::string, std::vector<T>>& arrays,
                              const std::string& name, std::size_t size,
                              const std::filesystem::path& file) {
  const auto it = arrays.find(name);
  if (it == arrays.end())
    throw bad(file, "this checkpoint has no '" + name +
                        "': it was written for another scene; restart with the scene and --set "
                        "options that wrote it");
  if (size && it->second.size() != size)
    throw bad(file, "'" + name + "' holds " + std::to_string(it->second.size()) +
                        " values where this scene needs " + std::to_string(size) +
                        ": the checkpoint was written for another scene or resolution; restart "
                        "with the scene and --set options that wrote it");
  return it->second;
}

}  // namespace

const std::vector<double>& Checkpoint::real(const std::string& name, std::size_t size) const {
  return checked(reals, name, size, file);
}

const std::vector<std::int64_t>& Checkpoint::integer(const std::string& name,
                                                     std::size_t size) const {
  return checked(integers, name, size, file);
}

void write_checkpoint(const std::filesystem::path& file, const Checkpoint& c) {
  const std::filesystem::path tmp = file.string() + ".tmp";
  H5::Exception::dontPrint();
  try {
    H5::H5File h5(tmp.string(), H5F_ACC_TRUNC);
    write_string(h5, "format", kMagic);
    write_string(h5, "scene", c.scene);
    write_string(h5, "version", c.version);
    for (const auto& [name, values] : c.reals)
      write_array(h5, "real_" + name, values, H5::PredType::IEEE_F64LE, H5::PredType::NATIVE_DOUBLE);
    for (const auto& [name, values] : c.integers)
      write_array(h5, "int_" + name, values, H5::PredType::STD_I64LE, H5::PredType::NATIVE_INT64);
    h5.close();
  } catch (const H5::Exception& e) {
    throw std::runtime_error(tmp.string() + ": HDF5 error writing the checkpoint: " + e.getDetailMsg());
  }
  std::error_code ec;
  std::filesystem::rename(tmp, file, ec);  // atomic on one file system
  if (ec) throw std::runtime_error(file.string() + ": cannot rename the checkpoint into place: " + ec.message());
}

Checkpoint read_checkpoint(const std::filesystem::path& file) {
  if (!std::filesystem::is_regular_file(file))
    throw bad(file, std::string("no such checkpoint (") + kWhatToGive + ")");
  H5::Exception::dontPrint();
  Checkpoint c;
  c.file = file;
  try {
    const H5::H5File h5(file.string(), H5F_ACC_RDONLY);
    if (read_string(h5, "format") != kMagic)
      throw bad(file, std::string("an HDF5 file but not a flotsam checkpoint; ") + kWhatToGive);
    c.scene = read_string(h5, "scene");
    c.version = read_string(h5, "version");
    for (hsize_t i = 0; i < h5.getNumObjs(); ++i) {
      const std::string name = h5.getObjnameByIdx(i);
      const H5::DataSet set = h5.openDataSet(name);
      if (name.rfind("real_", 0) == 0)
        c.reals[name.substr(5)] = read_array<double>(set, H5::PredType::NATIVE_DOUBLE);
      else if (name.rfind("int_", 0) == 0)
        c.integers[name.substr(4)] = read_array<std::int64_t>(set, H5::PredType::NATIVE_INT64);
    }
  } catch (const H5::Exception& e) {
    throw bad(file, "unreadable checkpoint (" + e.getDetailMsg() +
                        "): not an HDF5 file, or a damaged one; " + kWhatToGive);
  }
  return c;
}

}  // namespace flotsam
