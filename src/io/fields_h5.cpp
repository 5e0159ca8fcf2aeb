#include "flotsam/io/fields_h5.hpp"

#include <H5Cpp.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <stdexcept>

#include "flotsam/io/summary_json.hpp"  // json_number, write_text_atomically

// Why the file is opened and closed for every frame: HDF5 keeps metadata in memory while a file
// is open, so a run killed (SIGKILL, out of memory, wall-time limit) with the file open can leave
// it unreadable. Closing after each frame costs a few milliseconds per output time and leaves a
// file that always holds every frame written so far. The XDMF index is rewritten only after the
// frame is on disk, so it never names a frame the HDF5 file lacks.

namespace flotsam {

namespace {

// "000042": the contract's 6-digit frame name.
std::string frame_name(std::size_t index) {
  std::array<char, 24> buf{};
  std::snprintf(buf.data(), buf.size(), "%06zu", index);
  return buf.data();
}

// Every span of a frame must hold one value per particle; a mismatch is a caller's bug, and
// writing it anyway would give ParaView a frame whose arrays disagree.
std::size_t particle_count(const ParticleFrame& f) {
  const std::size_t n = f.x.size();
  const std::array<std::pair<const char*, std::size_t>, 9> sizes = {{
      {"y", f.y.size()},
      {"z", f.z.size()},
      {"vx", f.vx.size()},
      {"vy", f.vy.size()},
      {"vz", f.vz.size()},
      {"density", f.density.size()},
      {"pressure", f.pressure.size()},
      {"kind", f.kind.size()},
      {"body", f.body.size()},
  }};
  for (const auto& [name, size] : sizes) {
    if (size != n)
      throw std::invalid_argument("ParticleFrame: '" + std::string(name) + "' has " +
                                  std::to_string(size) + " values, x has " + std::to_string(n));
  }
  return n;
}

// The N x 3 row-major block the contract stores, from three coordinate arrays.
std::vector<double> interleave(std::span<const double> a, std::span<const double> b,
                               std::span<const double> c) {
  std::vector<double> out(3 * a.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    out[3 * i] = a[i];
    out[3 * i + 1] = b[i];
    out[3 * i + 2] = c[i];
  }
  return out;
}

// A contiguous dataset of shape (rows) or (rows, cols). HDF5 1.10 accepts zero-sized
// dimensions for contiguous datasets; it allocates no storage, and writing nothing is skipped
// because H5Dwrite rejects a null buffer.
void write_dataset(H5::Group& group, const char* name, const H5::PredType& file_type,
                   const H5::PredType& mem_type, const void* data, hsize_t rows, hsize_t cols) {
  const std::array<hsize_t, 2> dims = {rows, cols};
  const H5::DataSpace space(cols ? 2 : 1, dims.data());
  H5::DataSet set = group.createDataSet(name, file_type, space);
  if (rows > 0) set.write(data, mem_type);
}

void write_time(H5::Group& group, double time) {
  H5::Attribute attr =
      group.createAttribute("time", H5::PredType::IEEE_F64LE, H5::DataSpace(H5S_SCALAR));
  attr.write(H5::PredType::NATIVE_DOUBLE, &time);
}

void write_frame_group(H5::Group& g, const ParticleFrame& f, hsize_t n) {
  using P = H5::PredType;
  write_time(g, f.time);
  const std::vector<double> position = interleave(f.x, f.y, f.z);
  const std::vector<double> velocity = interleave(f.vx, f.vy, f.vz);
  // Little-endian file types fix the on-disk layout; native memory types let HDF5 convert.
  write_dataset(g, "position", P::IEEE_F64LE, P::NATIVE_DOUBLE, position.data(), n, 3);
  write_dataset(g, "velocity", P::IEEE_F64LE, P::NATIVE_DOUBLE, velocity.data(), n, 3);
  write_dataset(g, "density", P::IEEE_F64LE, P::NATIVE_DOUBLE, f.density.data(), n, 0);
  write_dataset(g, "pressure", P::IEEE_F64LE, P::NATIVE_DOUBLE, f.pressure.data(), n, 0);
  write_dataset(g, "kind", P::STD_I8LE, P::NATIVE_INT8, f.kind.data(), n, 0);
  write_dataset(g, "body", P::STD_I32LE, P::NATIVE_INT32, f.body.data(), n, 0);
}

std::runtime_error hdf5_error(const std::filesystem::path& file, const H5::Exception& e) {
  return std::runtime_error(file.string() + ": HDF5 error in " + e.getFuncName() + ": " +
                            e.getDetailMsg());
}

// One <DataItem> pointing into fields.h5. The file name is relative so that an output
// directory can be moved or copied and still open in ParaView.
std::string data_item(const std::string& frame, const char* set, std::size_t n, int cols,
                      const char* number_type, int precision) {
  std::ostringstream s;
  s << "<DataItem Dimensions=\"" << n;
  if (cols) s << ' ' << cols;
  s << "\" NumberType=\"" << number_type << "\" Precision=\"" << precision
    << "\" Format=\"HDF\">fields.h5:/frames/" << frame << "/" << set << "</DataItem>";
  return s.str();
}

std::string attribute(const std::string& frame, const char* name, const char* type, std::size_t n,
                      int cols, const char* number_type, int precision) {
  return std::string("        <Attribute Name=\"") + name + "\" AttributeType=\"" + type +
         "\" Center=\"Node\">\n          " +
         data_item(frame, name, n, cols, number_type, precision) + "\n        </Attribute>\n";
}

std::string xdmf_grid(std::size_t index, double time, std::size_t n) {
  const std::string frame = frame_name(index);
  std::ostringstream s;
  s << "      <Grid Name=\"" << frame << "\" GridType=\"Uniform\">\n"
    << "        <Time Value=\"" << json_number(time) << "\"/>\n"
    << "        <Topology TopologyType=\"Polyvertex\" NumberOfElements=\"" << n
    << "\" NodesPerElement=\"1\"/>\n"
    << "        <Geometry GeometryType=\"XYZ\">\n          "
    << data_item(frame, "position", n, 3, "Float", 8) << "\n        </Geometry>\n"
    << attribute(frame, "velocity", "Vector", n, 3, "Float", 8)
    << attribute(frame, "density", "Scalar", n, 0, "Float", 8)
    << attribute(frame, "pressure", "Scalar", n, 0, "Float", 8)
    << attribute(frame, "kind", "Scalar", n, 0, "Int", 1)
    << attribute(frame, "body", "Scalar", n, 0, "Int", 4) << "      </Grid>\n";
  return s.str();
}

}  // namespace

FieldsWriter::FieldsWriter(const std::filesystem::path& dir, std::optional<double> resume_at)
    : h5_(dir / "fields.h5"), xdmf_(dir / "fields.xdmf") {
  // Errors reach the caller as exceptions naming the file; HDF5's own stack dump on stderr
  // would only bury that message.
  H5::Exception::dontPrint();
  if (resume_at && std::filesystem::exists(h5_)) {
    // Keep the frames up to the checkpoint, in order; drop those written after it.
    const double limit = *resume_at + 1e-11 * std::max(1.0, std::abs(*resume_at));
    try {
      H5::H5File file(h5_.string(), H5F_ACC_RDWR);
      bool dropping = false;
      for (std::size_t i = 0;; ++i) {
        const std::string path = "/frames/" + frame_name(i);
        if (!file.nameExists(path)) break;
        H5::Group group = file.openGroup(path);
        double time = 0.0;
        group.openAttribute("time").read(H5::PredType::NATIVE_DOUBLE, &time);
        hsize_t n = 0;
        group.openDataSet("density").getSpace().getSimpleExtentDims(&n);
        group.close();
        dropping = dropping || time > limit;  // frames run in time: all later ones go too
        if (dropping) {
          file.unlink(path);
          continue;
        }
        times_.push_back(time);
        counts_.push_back(n);
      }
      file.close();
    } catch (const H5::Exception& e) {
      throw hdf5_error(h5_, e);
    }
    write_xdmf();
    return;
  }
  try {
    H5::H5File file(h5_.string(), H5F_ACC_TRUNC);
    file.createGroup("/frames");
    file.close();
  } catch (const H5::Exception& e) {
    throw hdf5_error(h5_, e);
  }
  write_xdmf();
}

void FieldsWriter::write(const ParticleFrame& frame) {
  const std::size_t n = particle_count(frame);
  const std::string path = "/frames/" + frame_name(times_.size());
  try {
    H5::H5File file(h5_.string(), H5F_ACC_RDWR);
    // A frame left half-written by an earlier failed write (disk full) is replaced.
    if (file.nameExists(path)) file.unlink(path);
    H5::Group group = file.createGroup(path);
    write_frame_group(group, frame, n);
    group.close();
    file.close();
  } catch (const H5::Exception& e) {
    throw hdf5_error(h5_, e);
  }
  times_.push_back(frame.time);
  counts_.push_back(n);
  write_xdmf();
}

void FieldsWriter::write_xdmf() const {
  std::ostringstream s;
  s << "<?xml version=\"1.0\" ?>\n"
    << "<Xdmf Version=\"3.0\">\n"
    << "  <Domain>\n"
    << "    <Grid Name=\"frames\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
  for (std::size_t i = 0; i < times_.size(); ++i) s << xdmf_grid(i, times_[i], counts_[i]);
  s << "    </Grid>\n  </Domain>\n</Xdmf>\n";
  write_text_atomically(xdmf_, s.str());
}

}  // namespace flotsam
