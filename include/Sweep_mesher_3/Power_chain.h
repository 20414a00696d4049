// SPDX-License-Identifier: GPL-3.0-or-later
// The power chain of the paper's Fig. 9 (doc: shared cases.md) as an Assembly_3: two link
// plates swept along z, each with two pin holes, and two pins cut at the plate faces into five
// sweep volumes each; one disk cap mesh serves all ten pin volumes and rims all four holes.
#ifndef SWEEP_MESHER_3_POWER_CHAIN_H
#define SWEEP_MESHER_3_POWER_CHAIN_H

#include <Sweep_mesher_3/Assembly_3.h>
#include <Sweep_mesher_3/Profile_sweep_3.h>
#include <Sweep_mesher_3/mesh_cap_unstructured.h>
#include <array>
#include <chrono>
#include <map>
#include <string>

namespace Sweep_mesher_3 {

inline constexpr const char* power_chain_about =
    "Fig. 9: power chain, two link plates and two pins cut into 12 sweep volumes, meshed conformally";
inline constexpr std::size_t power_chain_paper_hexes = 33940;

struct Power_chain_parameters {
  // About the paper's 33940 hexes: 4 layers per plate (0.25 / 0.0556 = 4.496) and 9 in the
  // middle pin segments; 0.0555 would give 5 per plate and some 38000 hexes.
  double element_size = 0.0556;
  // Interval counts fixed by edge name: "pin disk boundary", "pin A circle at z=0.25" (pins A
  // at x = -1.5 and B at x = 1.5; z = -0.25, 0, 0.25, 0.75, 1, 1.25), "plate 1 outline at
  // z=0", "plate 2 outline at z=1", "plate 1 thickness", "pin B segment 3" (segments 1 to 5
  // from the bottom). Counts that shared faces force to agree but are fixed apart are an error.
  std::map<std::string, std::size_t> fixed_intervals;
};

namespace internal {

struct Power_chain_layout {
  static constexpr double plate_radius = 1.0, hole_radius = 0.45, centre = 1.5;
  static constexpr std::array<double, 6> cuts = {-0.25, 0.0, 0.25, 0.75, 1.0, 1.25};
  static constexpr std::array<const char*, 6> cut_names = {"-0.25", "0", "0.25", "0.75", "1", "1.25"};
  static constexpr std::array<const char*, 2> pins = {"A", "B"};
  // Plate p spans cuts plate_cut[p] to plate_cut[p] + 1; pin segment plate_cut[p] lies in it.
  static constexpr std::array<std::size_t, 2> plate_cut = {1, 3};

  static std::string circle(std::size_t pin, std::size_t cut) {
    return std::string("pin ") + pins[pin] + " circle at z=" + cut_names[cut];
  }
  static std::string outline(std::size_t plate, std::size_t cut) {
    return "plate " + std::to_string(plate + 1) + " outline at z=" + cut_names[cut];
  }
  static std::string thickness(std::size_t plate) { return "plate " + std::to_string(plate + 1) + " thickness"; }
  static std::string segment(std::size_t pin, std::size_t s) {
    return std::string("pin ") + pins[pin] + " segment " + std::to_string(s + 1);
  }
};

} // namespace internal

// Runs the interval matching, builds the assembly and meshes it. Named parameters go to
// Assembly_3::mesh (edge_nodes, layer_fit, threads, compute_quality, ...).
template <class Kernel, class NamedParameters = No_parameters>
Assembly_result<Kernel> mesh_power_chain(const Power_chain_parameters& parameters = {},
                                         const NamedParameters& np = {}) {
  using L = internal::Power_chain_layout;
  using P2 = Path_kernel::Point_2;
  using P3 = Path_kernel::Point_3;
  using V3 = Path_kernel::Vector_3;
  const auto start = std::chrono::steady_clock::now();
  const double pi = std::acos(-1.0), h = parameters.element_size;
  const std::size_t n_cuts = L::cuts.size();

  // Interval matching over the chain's edges.
  Interval_matching im;
  const std::size_t disk = im.add_edge("pin disk boundary", 2 * pi * L::hole_radius);
  im.require_even(disk);
  im.set_minimum(disk, 6);
  for (std::size_t pin = 0; pin < 2; ++pin)
    for (std::size_t c = 0; c < n_cuts; ++c)
      im.match(im.add_edge(L::circle(pin, c), 2 * pi * L::hole_radius), disk,
               "the disk cap mesh is reused by every pin volume and rims every hole");
  for (std::size_t p = 0; p < 2; ++p) {
    const std::size_t c = L::plate_cut[p];
    const std::size_t bottom = im.add_edge(L::outline(p, c), 6 + 2 * pi);
    const std::size_t top = im.add_edge(L::outline(p, c + 1), 6 + 2 * pi);
    for (std::size_t e : {bottom, top}) { im.require_even(e); im.set_minimum(e, 8); }
    im.match(bottom, top, "plate " + std::to_string(p + 1) + " sweeps its bottom face onto its top face");
    im.add_edge(L::thickness(p), L::cuts[c + 1] - L::cuts[c]);
  }
  for (std::size_t pin = 0; pin < 2; ++pin)
    for (std::size_t s = 0; s + 1 < n_cuts; ++s) {
      const std::size_t e = im.add_edge(L::segment(pin, s), L::cuts[s + 1] - L::cuts[s]);
      for (std::size_t p = 0; p < 2; ++p)
        if (L::plate_cut[p] == s)
          im.match(e, im.edge(L::thickness(p)),
                   L::segment(pin, s) + " shares its side with the hole of plate " + std::to_string(p + 1));
    }
  for (const auto& [name, count] : parameters.fixed_intervals) im.fix(im.edge(name), count);
  const std::vector<std::size_t> counts = im.solve(h);
  const auto count = [&](const std::string& name) { return counts[im.edge(name)]; };
  const std::size_t n_circle = count("pin disk boundary");

  Assembly_3<Kernel> assembly;
  std::array<std::array<std::size_t, L::cuts.size()>, 2> circle_loop;
  for (std::size_t pin = 0; pin < 2; ++pin)
    for (std::size_t c = 0; c < n_cuts; ++c) circle_loop[pin][c] = assembly.add_loop(L::circle(pin, c));

  // Pin volumes: the disk meshed once, placed on every cut.
  std::array<std::array<Sweep_volume_3<Kernel>, L::cuts.size() - 1>, 2> pin_volume;
  for (std::size_t pin = 0; pin < 2; ++pin)
    for (std::size_t s = 0; s + 1 < n_cuts; ++s) {
      const double x = (pin == 0 ? -1 : 1) * L::centre;
      Profile_sweep_3 sweep;
      sweep.path = Sweep_path::segment(P3(x, 0, L::cuts[s]), P3(x, 0, L::cuts[s + 1]));
      sweep.initial_normal = V3(1, 0, 0);
      sweep.source = Profile(Profile_loop({Profile_piece::circle(P2(0, 0), L::hole_radius,
                                                                 Node_distribution::uniform(n_circle))}));
      sweep.levels = Level_distribution::uniform(int(count(L::segment(pin, s))));
      pin_volume[pin][s] = make_sweep_volume<Kernel>(sweep);
    }
  const auto& pin_loops = pin_volume[0][0].source.loops;
  const Quad_mesh<Kernel> disk_mesh = mesh_cap_unstructured<Kernel>(pin_volume[0][0].source.surface, pin_loops, h);
  const auto placed = [](const Quad_mesh<Kernel>& mesh, const auto& surface) {
    Quad_mesh<Kernel> copy = mesh;
    const auto uv = uv_map<Kernel>(copy);
    for (auto v : copy.vertices()) copy.point(v) = surface(uv[v].x(), uv[v].y());
    return copy;
  };
  std::array<std::array<std::size_t, L::cuts.size()>, 2> disk_cap;
  for (std::size_t pin = 0; pin < 2; ++pin)
    for (std::size_t c = 0; c < n_cuts; ++c) {
      const auto& surface = c + 1 < n_cuts ? pin_volume[pin][c].source.surface : pin_volume[pin][c - 1].target.surface;
      disk_cap[pin][c] = assembly.add_cap(std::string("pin ") + L::pins[pin] + " disk at z=" + L::cut_names[c],
                                          placed(disk_mesh, surface), pin_loops, {{circle_loop[pin][c], false}});
    }

  // Plates: outline = two segments and two arcs, holes = circles at the pins' nodes, reversed
  // into clockwise loops from the same first node: hole node i is rim node (n - i) mod n.
  std::vector<std::pair<Sweep_volume_3<Kernel>, std::array<std::size_t, 2>>> plates;
  std::shared_ptr<const Quad_mesh<Kernel>> first_plate_mesh;
  for (std::size_t p = 0; p < 2; ++p) {
    const std::size_t c = L::plate_cut[p];
    const std::size_t n_outline = count(L::outline(p, c));
    const std::size_t arc = std::min(std::max<std::size_t>(1, std::size_t(std::lround(double(n_outline) * pi / (6 + 2 * pi)))),
                                     n_outline / 2 - 1);
    const std::size_t side = n_outline / 2 - arc;
    const double a = L::centre, r = L::plate_radius;
    Profile_loop outline({Profile_piece::segment(P2(-a, -r), P2(a, -r), Node_distribution::uniform(side)),
                          Profile_piece::arc(P2(a, 0), r, -pi / 2, pi / 2, Node_distribution::uniform(arc)),
                          Profile_piece::segment(P2(a, r), P2(-a, r), Node_distribution::uniform(side)),
                          Profile_piece::arc(P2(-a, 0), r, pi / 2, 3 * pi / 2, Node_distribution::uniform(arc))});
    std::vector<Profile_loop> holes;
    for (double x : {-a, a})
      holes.push_back(Profile_loop({Profile_piece::circle(P2(x, 0), L::hole_radius, Node_distribution::uniform(n_circle))}));
    Profile_sweep_3 sweep;
    sweep.path = Sweep_path::segment(P3(0, 0, L::cuts[c]), P3(0, 0, L::cuts[c + 1]));
    sweep.initial_normal = V3(1, 0, 0);
    sweep.source = Profile(outline, holes);
    sweep.levels = Level_distribution::uniform(int(count(L::thickness(p))));
    Sweep_volume_3<Kernel> volume = make_sweep_volume<Kernel>(sweep);

    // Plate 2 is plate 1 moved up: the same (u,v) loops take the same mesh.
    Quad_mesh<Kernel> bottom = p == 1 && count(L::outline(0, L::plate_cut[0])) == n_outline
                                   ? placed(*first_plate_mesh, volume.source.surface)
                                   : mesh_cap_unstructured<Kernel>(volume.source.surface, volume.source.loops, h);
    if (p == 0) first_plate_mesh = std::make_shared<const Quad_mesh<Kernel>>(bottom);
    const std::string plate = "plate " + std::to_string(p + 1);
    const std::size_t bottom_outline = assembly.add_loop(L::outline(p, c));
    const std::size_t top_outline = assembly.add_loop(L::outline(p, c + 1));
    const std::size_t bottom_cap = assembly.add_cap(
        plate + " bottom face", std::move(bottom), volume.source.loops,
        {{bottom_outline, false}, {circle_loop[0][c], true}, {circle_loop[1][c], true}});
    const std::size_t top_cap = assembly.add_cap(
        plate + " top face", {{top_outline, false}, {circle_loop[0][c + 1], true}, {circle_loop[1][c + 1], true}});
    plates.push_back({std::move(volume), {bottom_cap, top_cap}});
  }
  // Tags: 0 and 1 the plates, then pin A's segments bottom to top, then pin B's.
  for (std::size_t p = 0; p < 2; ++p)
    assembly.add_volume("plate " + std::to_string(p + 1), plates[p].first, plates[p].second[0], plates[p].second[1]);
  for (std::size_t pin = 0; pin < 2; ++pin)
    for (std::size_t s = 0; s + 1 < n_cuts; ++s)
      assembly.add_volume(L::segment(pin, s), pin_volume[pin][s], disk_cap[pin][s], disk_cap[pin][s + 1]);

  const double seconds_caps = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  Assembly_result<Kernel> result = assembly.mesh(np);
  result.seconds_cap_meshing = seconds_caps;
  result.report.seconds = seconds_caps + result.seconds_meshing;
  for (std::size_t e = 0; e < im.size(); ++e) result.intervals.emplace_back(im.name(e), counts[e]);
  return result;
}

} // namespace Sweep_mesher_3

#endif
