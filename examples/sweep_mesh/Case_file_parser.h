// SPDX-License-Identifier: GPL-3.0-or-later
// The case-file vocabulary (doc/case_file.md) shared by the single-volume and the assembly
// reader: JSON shapes, paths, profiles, laws, levels and meshers read into a Profile_sweep_3,
// each error a Sweep_error(parse_error) naming the JSON pointer of the field at fault.
#ifndef SWEEP_MESH_CASE_FILE_PARSER_H
#define SWEEP_MESH_CASE_FILE_PARSER_H

#include "Sweep_case.h"

#include <Sweep_mesher_3/Profile_sweep_3.h>
#include <Sweep_mesher_3/paths/Profile_cap.h>
#include <Sweep_mesher_3/Sweep_error.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace Sweep_mesher_3 {
namespace internal {

// What both kinds of case file say about themselves.
struct Case_header {
  std::string name, about;  // name: the source's stem when the file gives none
  Edge_nodes edge_nodes = Edge_nodes::follow;
  std::size_t paper_hexes = 0;
};

// One sweep volume as read, before the sweep's own checks.
struct Case_file_data {
  Case_header header;
  Profile_sweep_3 sweep;
  bool structured_cap = false;
  std::array<std::size_t, 4> cap_corners{};
  double element_size = 0;                 // the unstructured cap mesher's
  bool corners_given = false;
  bool levels_given = false;               // layers or levels in the file (else: the assembly's matching)
  std::string mesher_pointer = "/mesher";  // where the mesher was given, for later messages
  std::array<std::string, 2> cap_pointers;  // where a cap with an extent was given (source, target)
  // Where the sweep's own errors point (Profile_sweep_error): the volume, its profile (or the
  // triangle-mesh cap that gives it), its element size (or the mesher's).
  std::string at, profile_pointer, element_size_pointer;
};

// A function of the variables an expression names ("1 - 0.3*cos(2*phi)").
using Case_function = std::function<double(const double*)>;

// Reads the vocabulary for one source (a file name, which starts every message); the assembly
// reader keeps one per volume, labelled with the volume's name.
class Case_file_parser {
public:
  using json = nlohmann::json;
  using Keys = std::vector<std::string>;

  // `label` follows the JSON pointer in messages: " (volume 'pin')" inside an assembly.
  explicit Case_file_parser(std::string source, std::string label = "")
    : source_(std::move(source)), label_(std::move(label)) {}

  [[noreturn]] void fail(const std::string& pointer, const std::string& message) const {
    throw Sweep_error(Error_code::parse_error, source_ + ": " +
                                                   (pointer.empty() ? std::string("(top level)") : pointer) + label_ +
                                                   ": " + message);
  }
  // An error found once the whole description is assembled (the sweep's own checks).
  [[noreturn]] void fail_whole(const std::string& message) const {
    throw Sweep_error(Error_code::parse_error, source_ + ": " + message);
  }
  // At `pointer`, or about the whole file when it is empty.
  [[noreturn]] void fail_in(const std::string& pointer, const std::string& message) const {
    if (pointer.empty()) fail_whole(message);
    fail(pointer, message);
  }
  const std::string& source() const { return source_; }
  const std::string& label() const { return label_; }

  // A single-volume file.
  Case_file_data parse(const json& root) const;

  // The header, in two parts that a single-volume file reads on either side of its volume, so
  // that its errors come in the file's order: the name and about, then edge_nodes and paper_hexes.
  void read_title(const json& root, Case_header& header) const;
  void read_choices(const json& root, Case_header& header) const;

  // The sweep-volume keys of object `j` at JSON pointer `at` (the caller checks which keys may
  // appear): path, profiles, laws, caps, levels, mesher, element_size, even_loops. A missing
  // mesher is `default_mesher` (with its own pointer); `levels_optional`: neither layers nor
  // levels is fine (an assembly's interval matching chooses the count).
  void volume(const json& j, const std::string& at, const std::pair<const json*, std::string>* default_mesher,
              bool levels_optional, Case_file_data& f) const;
  // The blend's loops that cannot correspond as `s.blend_by` says, named by their pointers.
  void check_blend_counts(const Profile_sweep_3& s, const std::string& at) const;
  // {"structured": {...}} or {"unstructured": {...}} into f's cap fields.
  void mesher(const json& j, const std::string& pointer, Case_file_data& f) const;

  // ---- JSON shapes, for the assembly reader too

  static std::string kind(const json& j) {
    switch (j.type()) {
    case json::value_t::object: return "an object";
    case json::value_t::array: return "an array";
    case json::value_t::string: return "a string";
    case json::value_t::boolean: return "a boolean";
    case json::value_t::null: return "null";
    default: return j.is_number() ? "a number" : "a value";
    }
  }
  static std::string join(const Keys& keys) {
    std::string s;
    for (const auto& k : keys) s += (s.empty() ? "" : ", ") + k;
    return s;
  }
  static std::string child(const std::string& pointer, const std::string& key) { return pointer + "/" + key; }
  static std::string child(const std::string& pointer, std::size_t index) { return pointer + "/" + std::to_string(index); }

  void expect_object(const json& j, const std::string& pointer) const {
    if (!j.is_object()) fail(pointer, "expected an object, got " + kind(j));
  }
  void only_keys(const json& j, const std::string& pointer, const Keys& keys) const {
    expect_object(j, pointer);
    for (auto it = j.begin(); it != j.end(); ++it)
      if (std::find(keys.begin(), keys.end(), it.key()) == keys.end())
        fail(pointer, "unknown key '" + it.key() + "'; expected one of " + join(keys));
  }
  static const json* find(const json& j, const std::string& key) {
    const auto it = j.find(key);
    return it == j.end() ? nullptr : &*it;
  }
  const json& need(const json& j, const std::string& pointer, const std::string& key) const {
    const json* v = find(j, key);
    if (!v) fail(child(pointer, key), "missing");
    return *v;
  }
  std::string string(const json& j, const std::string& pointer) const {
    if (!j.is_string()) fail(pointer, "expected a string, got " + kind(j));
    return j.get<std::string>();
  }
  double positive(const json& j, const std::string& pointer) const {
    const double x = number(j, pointer);
    if (!(x > 0)) fail(pointer, "must be positive, got " + j.dump());
    return x;
  }
  const json& array(const json& j, const std::string& pointer, std::size_t least, const std::string& what) const {
    if (!j.is_array()) fail(pointer, "expected an array of " + what + ", got " + kind(j));
    if (j.size() < least)
      fail(pointer, "needs at least " + std::to_string(least) + " " + what + ", got " + std::to_string(j.size()));
    return j;
  }

private:
  using P2 = Path_kernel::Point_2;
  using P3 = Path_kernel::Point_3;
  using V3 = Path_kernel::Vector_3;
  // Counts beyond these would only exhaust memory.
  static constexpr long long max_count = 10000000;
  static constexpr long long max_integer = 1000000000000LL;

  // An object with exactly one of `keys`: which one, and its value.
  std::pair<std::string, const json*> one_of(const json& j, const std::string& pointer, const Keys& keys) const;

  double number(const json& j, const std::string& pointer) const {
    if (!j.is_number()) fail(pointer, "expected a number, got " + kind(j));
    const double x = j.get<double>();
    if (!std::isfinite(x)) fail(pointer, "must be finite, got " + j.dump());
    return x;
  }
  long long integer(const json& j, const std::string& pointer, long long least, long long most) const;
  bool boolean(const json& j, const std::string& pointer) const {
    if (!j.is_boolean()) fail(pointer, "expected true or false, got " + kind(j));
    return j.get<bool>();
  }
  std::string choice(const json& j, const std::string& pointer, const Keys& words) const {
    const std::string s = string(j, pointer);
    if (std::find(words.begin(), words.end(), s) == words.end())
      fail(pointer, "expected one of " + join(words) + ", got '" + s + "'");
    return s;
  }
  template <std::size_t N>
  std::array<double, N> numbers(const json& j, const std::string& pointer) const {
    if (!j.is_array() || j.size() != N)
      fail(pointer, "expected an array of " + std::to_string(N) + " numbers, got " +
                        (j.is_array() ? "an array of " + std::to_string(j.size()) : kind(j)));
    std::array<double, N> x;
    for (std::size_t i = 0; i < N; ++i) x[i] = number(j[i], child(pointer, i));
    return x;
  }
  P2 point2(const json& j, const std::string& pointer) const {
    const auto x = numbers<2>(j, pointer);
    return P2(x[0], x[1]);
  }
  P3 point3(const json& j, const std::string& pointer) const {
    const auto x = numbers<3>(j, pointer);
    return P3(x[0], x[1], x[2]);
  }
  V3 vector3(const json& j, const std::string& pointer) const {
    const auto x = numbers<3>(j, pointer);
    return V3(x[0], x[1], x[2]);
  }
  static double radians(double degrees);
  double degrees(const json& j, const std::string& pointer) const { return radians(number(j, pointer)); }
  double optional_degrees(const json& j, const std::string& pointer, const std::string& key) const {
    const json* v = find(j, key);
    return v ? degrees(*v, child(pointer, key)) : 0.0;
  }
  P2 optional_centre(const json& j, const std::string& pointer) const {
    const json* v = find(j, "centre");
    return v ? point2(*v, child(pointer, "centre")) : P2(0, 0);
  }

  // A library constructor's own check, reported at the object that was being built.
  template <class F>
  auto build(const std::string& pointer, F f) const -> decltype(f()) {
    try {
      return f();
    } catch (const Sweep_error& e) {
      fail(pointer, e.what());
    }
  }

  Case_function expression(const json& j, const std::string& pointer, const std::vector<std::string>& variables) const;

  // `previous_end`: where the piece before ends, inside a composite; a piece may then leave
  // out its start.
  P3 start_point(const json& j, const std::string& pointer, const std::string& key,
                 const std::optional<P3>& previous_end) const;
  Sweep_path path(const json& j, const std::string& pointer, const std::optional<P3>& previous_end,
                  int depth = 0) const;

  Node_distribution distribution(const json& j, const std::string& pointer, bool target) const;
  Node_distribution optional_distribution(const json& j, const std::string& pointer, bool target) const;
  std::function<double(double)> radius_function(const json& j, const std::string& pointer) const;
  Profile_loop loop(const json& j, const std::string& pointer, bool target) const;
  Profile profile(const json& j, const std::string& pointer, bool target) const;

  // A number (constant), [at_0, at_1] (linear) or an expression in t; values in degrees
  // become radians.
  Profile_sweep_3::Law law(const json& j, const std::string& pointer, bool in_degrees = false) const;
  // {"degrees": total} turns linearly from 0; an array or an expression is a law in degrees.
  Profile_sweep_3::Law twist(const json& j, const std::string& pointer) const;
  Profile_sweep_3::Height height(const json& j, const std::string& pointer) const;
  // The caps object at `pointer`: heights, control nets and meshes; a source mesh has given
  // the profile (`source_mesh`).
  void caps(const json& j, const std::string& pointer, const std::optional<Triangulated_cap>& source_mesh,
            Case_file_data& f) const;
  // {"bezier": {...}} or {"nurbs": {...}}: a control net in (p, q, h).
  Profile_cap cap_surface(const json& j, const std::string& pointer) const;
  // control[i][j]: an array (along u) of arrays (along v) of [p, q, h], rows of one length.
  std::vector<std::vector<P3>> control_net(const json& j, const std::string& pointer) const;
  // The triangle mesh file named at `pointer`, relative to the case file's folder.
  Triangulated_cap triangulated_cap(const json& j, const std::string& pointer) const;
  Level_distribution levels(const json& j, const std::string& pointer) const;

  std::string source_, label_;
};

// The Sweep_case of parsed data: the sweep's own checks and the structured cap's corners.
// Their errors are reported at `at`, the volume's JSON pointer ("": the whole file).
// Instantiated for Epick and Epeck in read_case_file.cpp.
template <class Kernel>
Sweep_case<Kernel> make_case_from_file(const Case_file_parser& parser, Case_file_data& f, const std::string& at,
                                       const Case_size_guard& size_guard = {});

// The JSON document in the file `path`. A file that cannot be read: Sweep_error(io_error);
// one that is not JSON: parse_error with nlohmann's line and column.
nlohmann::json read_json_file(const std::string& path);

} // namespace internal
} // namespace Sweep_mesher_3

#endif
