#include "protocol/output/xdmf_writer.hpp"

#include <charconv>
#include <stdexcept>
#include <utility>

#include "protocol/output/atomic_file.hpp"
#include "protocol/output/checkpoint_archive.hpp"

namespace awj::protocol::output {

void XdmfWriter::save(CheckpointWriter& archive, const std::string& prefix) const {
  archive.put_text(prefix + ".grids", grids_);
  archive.put_count(prefix + ".grid_count", static_cast<std::int64_t>(grid_count_));
}

void XdmfWriter::restore(const CheckpointReader& archive, const std::string& prefix) {
  grids_ = archive.text(prefix + ".grids");
  grid_count_ = static_cast<std::size_t>(archive.count(prefix + ".grid_count"));
}
namespace {

void append_escaped(std::string& out, std::string_view text) {
  for (const char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&apos;"; break;
      default: out += c;
    }
  }
}

void append_number(std::string& out, double value) {
  char buffer[32];
  // Shortest representation that reads back to the same double.
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  out.append(buffer, result.ptr);
}

void append_number(std::string& out, std::size_t value) {
  char buffer[24];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  out.append(buffer, result.ptr);
}

// <DataItem Dimensions="rows cols" NumberType=... Format="HDF">file:/dataset</DataItem>
void append_data_item(std::string& out, std::string_view indent, std::size_t rows, std::size_t cols,
                      bool integer, std::string_view h5_file, std::string_view dataset) {
  out += indent;
  out += "<DataItem Dimensions=\"";
  append_number(out, rows);
  out += ' ';
  append_number(out, cols);
  out += integer ? "\" NumberType=\"Int\" Precision=\"4\"" : "\" NumberType=\"Float\" Precision=\"8\"";
  out += " Format=\"HDF\">";
  append_escaped(out, h5_file);
  out += ":/";
  append_escaped(out, dataset);
  out += "</DataItem>\n";
}

}  // namespace

const char* xdmf_attribute_type(int components) {
  switch (components) {
    case 1: return "Scalar";
    case 3: return "Vector";
    case 6: return "Tensor6";
    case 9: return "Tensor";
    default: return nullptr;
  }
}

XdmfWriter::XdmfWriter(std::string collection_name, Topology topology)
    : name_(std::move(collection_name)), topology_(topology) {}

void XdmfWriter::add_grid(double time, std::string_view h5_file, std::size_t n_points,
                          std::size_t n_cells, std::span<const Field> fields) {
  // Validate first so a bad call leaves the collection unchanged.
  for (const Field& f : fields) {
    if (xdmf_attribute_type(f.components) == nullptr) {
      throw std::invalid_argument("XDMF: field '" + f.name + "' has unsupported component count");
    }
  }
  std::string& out = grids_;
  out += "      <Grid Name=\"";
  append_escaped(out, name_);
  out += '_';
  append_number(out, grid_count_);
  out += "\" GridType=\"Uniform\">\n        <Time Value=\"";
  append_number(out, time);
  out += "\"/>\n";

  // XDMF 3 readers build no cells for a Polyvertex without connectivity, so
  // points carry an explicit one-node-per-cell list too.
  const bool hexahedra = topology_ == Topology::Hexahedra;
  const std::size_t cells = hexahedra ? n_cells : n_points;
  out += hexahedra ? "        <Topology TopologyType=\"Hexahedron\" NumberOfElements=\""
                   : "        <Topology TopologyType=\"Polyvertex\" NumberOfElements=\"";
  append_number(out, cells);
  out += hexahedra ? "\" NodesPerElement=\"8\">\n" : "\" NodesPerElement=\"1\">\n";
  append_data_item(out, "          ", cells, hexahedra ? 8 : 1, true, h5_file, "connectivity");
  out += "        </Topology>\n";

  out += "        <Geometry GeometryType=\"XYZ\">\n";
  append_data_item(out, "          ", n_points, 3, false, h5_file, "coordinates");
  out += "        </Geometry>\n";

  for (const Field& f : fields) {
    out += "        <Attribute Name=\"";
    append_escaped(out, f.name);
    out += "\" AttributeType=\"";
    out += xdmf_attribute_type(f.components);
    out += f.center == Field::Cell ? "\" Center=\"Cell\">\n" : "\" Center=\"Node\">\n";
    append_data_item(out, "          ", f.count, static_cast<std::size_t>(f.components), false,
                     h5_file, f.name);
    out += "        </Attribute>\n";
  }
  out += "      </Grid>\n";
  ++grid_count_;
}

std::string XdmfWriter::document() const {
  std::string doc;
  doc.reserve(grids_.size() + 512);
  doc += "<?xml version=\"1.0\" encoding=\"utf-8\"?>\n";
  doc += "<Xdmf xmlns:xi=\"http://www.w3.org/2001/XInclude\" Version=\"3.0\">\n";
  doc += "  <Domain>\n";
  doc += "    <Grid Name=\"";
  append_escaped(doc, name_);
  doc += "\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
  doc += grids_;
  doc += "    </Grid>\n";
  doc += "  </Domain>\n";
  doc += "</Xdmf>\n";
  return doc;
}

void XdmfWriter::write(const std::string& path) const { atomic_write_text(path, document()); }

}  // namespace awj::protocol::output
