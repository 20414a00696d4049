// SPDX-License-Identifier: GPL-3.0-or-later
// The OFF format as a polygon soup, shared by the quad-mesh and triangle-mesh readers: "OFF" or
// "STOFF" (each vertex followed by its (u,v)), the vertex, face and edge counts, the vertices,
// then "n i_1 .. i_n" per face; '#' starts a comment. Each malformed part is a parse_error that
// names the file and the part.
#ifndef SWEEP_MESHER_3_INTERNAL_OFF_SOUP_H
#define SWEEP_MESHER_3_INTERNAL_OFF_SOUP_H

#include <Sweep_mesher_3/Sweep_error.h>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <istream>
#include <sstream>
#include <string>
#include <vector>

namespace Sweep_mesher_3 {
namespace internal {

struct Off_soup {
  bool has_uv = false;                          // STOFF
  std::vector<std::array<double, 3>> points;
  std::vector<std::array<double, 2>> uv;        // per point, STOFF only
  std::vector<std::vector<std::size_t>> faces;  // indices into points, checked
};

inline Off_soup read_off_soup(const std::string& path, std::istream& in) {
  const auto fail = [&](const std::string& what) { throw Sweep_error(Error_code::parse_error, "'" + path + "': " + what); };
  std::vector<std::string> tokens;
  std::string line;
  while (std::getline(in, line)) {
    const auto hash = line.find('#');
    if (hash != std::string::npos) line.resize(hash);
    std::istringstream words(line);
    std::string w;
    while (words >> w) tokens.push_back(w);
  }
  if (in.bad()) throw Sweep_error(Error_code::io_error, "cannot read '" + path + "': read error");
  if (tokens.empty()) fail("the file is empty");
  std::size_t at = 0;
  const std::string header = tokens[at++];
  Off_soup soup;
  soup.has_uv = header == "STOFF";
  if (header != "OFF" && !soup.has_uv)
    fail("not an OFF file: it starts with '" + header.substr(0, 40) + "', expected OFF or STOFF");
  const auto integer = [&](const std::string& what) -> long {
    if (at >= tokens.size()) fail("the file ends before " + what + " (truncated)");
    const std::string& t = tokens[at++];
    long value = 0;
    const auto r = std::from_chars(t.data(), t.data() + t.size(), value);
    if (r.ec != std::errc() || r.ptr != t.data() + t.size()) fail("expected an integer for " + what + ", found '" + t + "'");
    return value;
  };
  const auto real = [&](const std::string& what) -> double {
    if (at >= tokens.size()) fail("the file ends before " + what + " (truncated)");
    const std::string& t = tokens[at++];
    char* end = nullptr;
    const double value = std::strtod(t.c_str(), &end);
    if (end != t.c_str() + t.size()) fail("expected a number for " + what + ", found '" + t + "'");
    if (!std::isfinite(value)) fail(what + " is NaN or infinite");
    return value;
  };
  const long nv = integer("the vertex count"), nf = integer("the face count");
  integer("the edge count");
  if (nv < 0 || nf < 0) fail("negative vertex or face count");
  if (nv == 0 || nf == 0) fail("the mesh has no " + std::string(nv == 0 ? "vertices" : "faces"));
  for (long i = 0; i < nv; ++i) {
    const std::string name = "vertex " + std::to_string(i);
    if (at >= tokens.size())
      fail("the file ends after " + std::to_string(i) + " of " + std::to_string(nv) + " vertices (truncated)");
    soup.points.push_back({real(name + "'s x"), real(name + "'s y"), real(name + "'s z")});
    if (soup.has_uv) soup.uv.push_back({real(name + "'s u"), real(name + "'s v")});
  }
  for (long f = 0; f < nf; ++f) {
    const std::string name = "face " + std::to_string(f);
    if (at >= tokens.size())
      fail("the file ends after " + std::to_string(f) + " of " + std::to_string(nf) + " faces (truncated)");
    const long degree = integer(name + "'s vertex count");
    if (degree < 1) fail(name + " has " + std::to_string(degree) + " vertices");
    soup.faces.emplace_back();
    for (long c = 0; c < degree; ++c) {
      const long index = integer(name + "'s vertex " + std::to_string(c));
      if (index < 0 || index >= nv)
        fail(name + " refers to vertex " + std::to_string(index) + ", outside 0.." + std::to_string(nv - 1));
      soup.faces.back().push_back(std::size_t(index));
    }
  }
  return soup;
}

} // namespace internal
} // namespace Sweep_mesher_3

#endif
