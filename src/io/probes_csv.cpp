#include "flotsam/io/probes_csv.hpp"

#include <stdexcept>

#include "flotsam/io/csv_text.hpp"

namespace flotsam {


ProbesWriter::ProbesWriter(const std::filesystem::path& file, bool append)
    : out_(file, append ? std::ios::app : std::ios::trunc), file_(file) {
  if (!out_) throw std::runtime_error(file_.string() + ": cannot open for writing");
  if (!append || std::filesystem::file_size(file) == 0)
    out_ << "t,probe,quantity,value\n" << std::flush;
}

void ProbesWriter::write(double t, const std::string& probe, const std::string& quantity,
                         double value) {
  // Flushed per row: a run that is killed keeps every value it measured.
  out_ << csv_time(t) << ',' << csv_field(probe) << ',' << csv_field(quantity) << ','
       << csv_value(value) << '\n'
       << std::flush;
  if (!out_) throw std::runtime_error(file_.string() + ": write failed (disk full?)");
}

}  // namespace flotsam
