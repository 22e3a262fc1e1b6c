#pragma once
// Helpers for the visit_state members of the FEM state (Solver, Nodes,
// ElementState, GaussPointState): one function lists a model's evolving
// values for both saving and restoring a checkpoint. A Visitor is any type
// with array(key, std::vector<T>&), scalar(key, T&), nested(name) and a
// static constexpr bool `saving` (protocol/output/checkpoint_archive.hpp has
// the ones that write and read an HDF5 checkpoint); the physics library
// itself knows no file format.
#include <array>
#include <cstddef>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

namespace awj::fem::state_visit {

// An array whose length the configured model fixes (one value per node,
// element, ...): on restore, a saved array of another length is refused
// naming the key (a checkpoint of another case), never half-applied.
template <class Visitor, class T>
void same_size(Visitor& v, std::string_view key, std::vector<T>& values) {
  const std::size_t expected = values.size();
  v.array(key, values);
  if constexpr (!Visitor::saving) {
    if (values.size() != expected)
      throw std::runtime_error("fem checkpoint: '" + std::string(key) + "' holds " + std::to_string(values.size()) +
                               " values where the configured model has " + std::to_string(expected) +
                               " (a checkpoint of another case?)");
  }
}

// A vector of fixed-size tuples (faces, slots) stored flat, N per item.
template <class Visitor, class T, std::size_t N>
void packed(Visitor& v, std::string_view key, std::vector<std::array<T, N>>& items) {
  std::vector<T> flat;
  if constexpr (Visitor::saving)
    for (const auto& item : items) flat.insert(flat.end(), item.begin(), item.end());
  v.array(key, flat);
  if constexpr (!Visitor::saving) {
    if (flat.size() % N != 0)
      throw std::runtime_error("fem checkpoint: '" + std::string(key) + "' is not a multiple of " +
                               std::to_string(N) + " values");
    items.resize(flat.size() / N);
    for (std::size_t i = 0; i < items.size(); ++i)
      for (std::size_t k = 0; k < N; ++k) items[i][k] = flat[N * i + k];
  }
}

// A C array of the model (per time level), stored as one array of N.
template <class Visitor, class T, std::size_t N>
void fixed(Visitor& v, std::string_view key, T (&values)[N]) {
  std::vector<T> copy(values, values + N);
  same_size(v, key, copy);
  for (std::size_t i = 0; i < N; ++i) values[i] = copy[i];
}

// Vectors of 3-vectors (x y z per item), stored flat.
template <class Visitor>
void vectors3(Visitor& v, std::string_view key, std::vector<Eigen::Vector3d>& items) {
  std::vector<double> flat(3 * items.size());
  for (std::size_t i = 0; i < items.size(); ++i)
    for (int c = 0; c < 3; ++c) flat[3 * i + c] = items[i][c];
  same_size(v, key, flat);
  for (std::size_t i = 0; i < items.size(); ++i)
    for (int c = 0; c < 3; ++c) items[i][c] = flat[3 * i + c];
}

template <class Visitor>
void vector3(Visitor& v, std::string_view key, Eigen::Vector3d& value) {
  std::vector<Eigen::Vector3d> one{value};
  vectors3(v, key, one);
  value = one[0];
}

}  // namespace awj::fem::state_visit
