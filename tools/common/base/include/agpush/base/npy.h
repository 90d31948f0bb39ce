#pragma once
/// @file
/// NumPy .npy files (format version 1.0), so that a matrix agpush writes is
/// `numpy.load`-able with nothing else: the magic "\x93NUMPY", the version,
/// a little-endian uint16 header length, an ASCII dict
/// `{'descr': '<f4', 'fortran_order': False, 'shape': (3, 2), }` padded with
/// spaces and a newline to a multiple of 64 bytes (what numpy writes), then
/// the elements in C order. Only the two element types agpush stores are
/// read and written: little-endian float32 ('<f4') and int64 ('<i8').

#include <cstdint>
#include <string>
#include <vector>

namespace agpush::base {

enum class NpyType { kFloat32, kInt64 };

struct NpyArray {
  NpyType type = NpyType::kFloat32;
  std::vector<std::int64_t> shape;  ///< one or two dimensions
  std::string data;                 ///< the elements' bytes, C order

  std::int64_t rows() const { return shape.empty() ? 0 : shape[0]; }
  std::int64_t cols() const { return shape.size() < 2 ? 1 : shape[1]; }
};

/// A (rows, cols) float32 matrix, row-major.
std::string EncodeNpyFloat32(const float* values, std::int64_t rows, std::int64_t cols);
/// A 1-D int64 vector.
std::string EncodeNpyInt64(const std::int64_t* values, std::int64_t n);

/// Parses an .npy file's bytes; `source` names it in errors, which are
/// std::invalid_argument naming what is wrong (magic, version, header key,
/// element type, Fortran order, shape, or a data size that does not match
/// the shape).
NpyArray DecodeNpy(const std::string& bytes, const std::string& source);

/// The elements of a decoded array of that type (throws std::invalid_argument
/// naming `source` for the other type).
std::vector<float> NpyFloat32Values(const NpyArray& a, const std::string& source);
std::vector<std::int64_t> NpyInt64Values(const NpyArray& a, const std::string& source);

}  // namespace agpush::base
