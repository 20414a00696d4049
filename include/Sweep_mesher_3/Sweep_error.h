// SPDX-License-Identifier: GPL-3.0-or-later
// The exception every step throws on bad input: a category a program can switch on and a
// message that names what is wrong.
#ifndef SWEEP_MESHER_3_SWEEP_ERROR_H
#define SWEEP_MESHER_3_SWEEP_ERROR_H

#include <stdexcept>
#include <string>

namespace Sweep_mesher_3 {

/// \ingroup PkgSweepMesher3Sweep
/// The category of a Sweep_error, for a program to switch on; the message says the rest.
enum class Error_code {
  invalid_argument,     ///< a parameter out of range (layers < 1, NaN, a negative count, ...)
  loop_mismatch,        ///< source and target loops do not correspond
  degenerate_loops,     ///< least-squares normal equations singular (all points on a line)
  invalid_mesh,         ///< a quad or hex mesh that is not what a step needs
  invalid_surface,      ///< a surface that folds or leaves its domain
  inverted_output,      ///< the result would hold inverted elements
  io_error,             ///< a file that cannot be read or written
  parse_error,          ///< a file whose content is malformed
  not_sweepable         ///< a solid that no one-to-one sweep meshes (sweep_detection.h)
};

/// \ingroup PkgSweepMesher3Sweep
/// The exception every step throws on bad input: an Error_code and a message (`what()`) that
/// names what is wrong and where (the loop, the node, the face, the file). A writer that
/// throws leaves no file behind.
class Sweep_error : public std::runtime_error {
public:
  /// An error of category `code` with `message`.
  Sweep_error(Error_code code, const std::string& message)
    : std::runtime_error(message), code_(code) {}
  /// The category.
  Error_code code() const { return code_; }
private:
  Error_code code_;
};

/// \ingroup PkgSweepMesher3Sweep
/// The Sweep_error of a layer that turns by 180 degrees or more about the sweep (its straight
/// hex edges would mesh another twist): the layers that would mesh it, for a front-end to
/// point at the field that sets the layers.
class Layer_turn_error : public Sweep_error {
public:
  /// `message`, and the number of layers that would mesh the twist.
  Layer_turn_error(const std::string& message, long long layers_needed)
    : Sweep_error(Error_code::invalid_argument, message), layers_needed_(layers_needed) {}
  long long layers_needed() const { return layers_needed_; }  ///< layers that would do

private:
  long long layers_needed_;
};

} // namespace Sweep_mesher_3

#endif
