#pragma once
// The mesh and field description shared by SnapshotSeries and XdmfWriter.

#include <cstddef>
#include <string>

namespace awj::protocol::output {

enum class Topology { Points, Hexahedra };

// One field of a snapshot, borrowed from the caller for the duration of write().
// count = number of points (Node) or cells (Cell); data holds count*components
// values, row-major. components: 1 scalar, 3 vector, 6 symmetric tensor
// (xx,yy,zz,xy,yz,zx, the order VTK uses for 6-component tensors -> XDMF
// "Tensor6"), 9 full tensor.
struct Field {
  std::string name;
  const double* data = nullptr;
  std::size_t count = 0;
  int components = 1;
  enum Center { Node, Cell } center = Node;
};

}  // namespace awj::protocol::output
