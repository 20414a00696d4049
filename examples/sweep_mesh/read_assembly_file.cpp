// SPDX-License-Identifier: GPL-3.0-or-later
// Reads assembly files in three passes (the volumes in the single-volume vocabulary, the
// interval matching, the loop bindings) and turns an Assembly_case into an Assembly_3 with its
// source caps meshed; compiled once, for Epick (the tool's and the tests' kernel).
#include "read_assembly_file.h"

#include "Case_file_parser.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <array>
#include <cmath>
#include <map>
#include <memory>
#include <queue>
#include <sstream>

namespace Sweep_mesher_3 {
namespace internal {
namespace {

// Reads an assembly in three passes: the volumes with their cap and loop names (in the
// single-volume vocabulary, by Case_file_parser), the interval matching that chooses the
// counts not given, and the loop bindings, whose directions come from the nodes' positions.
class Assembly_file_parser {
public:
  using json = nlohmann::json;
  static constexpr std::size_t npos = std::numeric_limits<std::size_t>::max();

  explicit Assembly_file_parser(const std::string& source) : top_(source) {}

  void read(const json& root) {
    read_top(root);
    const json& list = root.at("volumes");
    for (std::size_t i = 0; i < list.size(); ++i) read_volume(list[i], i);
    choose_counts();
  }

  template <class Kernel>
  Assembly_case<Kernel> build() {
    Assembly_case<Kernel> out;
    out.source = top_.source();
    out.name = header_.name;
    out.about = header_.about;
    out.paper_hexes = header_.paper_hexes;
    out.edge_nodes = header_.edge_nodes;
    for (Volume& v : volumes_)
      out.volumes.push_back({make_case_from_file<Kernel>(v.parser, v.file, v.at), v.source, v.target, v.at});
    bind_loops(out);
    for (const auto& [name, e] : loop_edge_) out.intervals.emplace_back("loop '" + name + "'", counts_[e]);
    for (const Volume& v : volumes_) out.intervals.emplace_back("layers of '" + v.name + "'", counts_[v.layer_edge]);
    return out;
  }

private:
  using Point = std::array<double, 3>;
  struct Cap {
    std::string name;
    std::size_t volume;  // the first volume that names it
    bool as_source;      // ... and as what
    std::vector<std::string> loops, loop_pointers;  // loop names, and where each was named
    std::size_t meshed_by = npos, projected_by = npos;
  };
  struct Volume {
    std::string name, at;
    Case_file_parser parser;
    Case_file_data file;
    std::size_t source = 0, target = 0;  // caps
    double element_size = 0;             // for the counts not given; 0: none
    std::string levels_pointer;          // the layers or levels field
    std::vector<std::size_t> loop_edges;
    std::size_t layer_edge = 0;
  };
  static constexpr double max_count = 1e7;  // as the case file's limit

  void read_top(const json& root) {
    const Case_file_parser& p = top_;
    p.expect_object(root, "");
    if (!root.contains("volumes")) p.fail("/volumes", "missing; a single sweep volume is read by read_case_file");
    p.only_keys(root, "", {"$schema", "name", "about", "paper_hexes", "element_size", "mesher", "edge_nodes", "volumes"});
    p.read_title(root, header_);
    p.read_choices(root, header_);
    if (const json* j = p.find(root, "element_size")) element_size_ = p.positive(*j, "/element_size");
    if (const json* j = p.find(root, "mesher")) {
      Case_file_data check;  // checked here even if every volume has its own
      p.mesher(*j, "/mesher", check);
      mesher_ = j;
    }
    p.array(root.at("volumes"), "/volumes", 1, "volumes");
  }

  void read_volume(const json& j, std::size_t i) {
    const std::string at = "/volumes/" + std::to_string(i);
    top_.expect_object(j, at);
    std::string name = "volume " + std::to_string(i);
    if (const json* n = top_.find(j, "name")) {
      name = top_.string(*n, at + "/name");
      if (name.empty()) top_.fail(at + "/name", "must not be empty");
    }
    for (const Volume& other : volumes_)
      if (other.name == name)
        top_.fail(at + "/name", "the name '" + name + "' is taken by " + other.at + "; volume names must differ");
    volumes_.push_back({name, at, Case_file_parser(top_.source(), " (volume '" + name + "')"), {}});
    Volume& v = volumes_.back();
    const Case_file_parser& p = v.parser;
    p.only_keys(j, at, {"name", "path", "initial_normal", "profile", "target_profile", "blend", "blend_by", "scale", "twist",
                        "caps",
                        "element_size", "layers", "levels", "mesher", "frame_samples", "source_cap", "target_cap",
                        "source_loops", "target_loops"});
    v.file.header.name = name;
    const std::pair<const json*, std::string> mesher{mesher_, "/mesher"};
    p.volume(j, at, &mesher, true, v.file);
    v.levels_pointer = at + (j.contains("levels") ? "/levels" : "/layers");
    const Case_file_data& d = v.file;
    if (j.contains("element_size")) v.element_size = d.sweep.element_size;
    else if (element_size_ > 0) v.element_size = element_size_;
    else if (!d.structured_cap) v.element_size = d.element_size;
    v.source = cap(i, j, "source_cap", "source_loops");
    v.target = cap(i, j, "target_cap", "target_loops");
  }

  // The cap that volume `v` names at `key` (source_cap or target_cap), its loops named by
  // `loops_key` or after the cap; a cap met before must have the same loops.
  std::size_t cap(std::size_t v, const json& j, const std::string& key, const std::string& loops_key) {
    const Volume& vol = volumes_[v];
    const Case_file_parser& p = vol.parser;
    const std::string at = vol.at + "/" + key;
    const std::string name = p.string(p.need(j, vol.at, key), at);
    if (name.empty()) p.fail(at, "must not be empty");
    if (key == "target_cap" && name == caps_[vol.source].name)
      p.fail(at, "is source_cap too; a volume sweeps its source cap onto another cap");
    const std::size_t n = vol.file.sweep.source.loops.size();
    std::vector<std::string> given;
    const std::string lp = vol.at + "/" + loops_key;
    if (const json* list = p.find(j, loops_key)) {
      p.array(*list, lp, 0, "loop names");
      if (list->size() != n)
        p.fail(lp, "expected " + std::to_string(n) + (n == 1 ? " name" : " names") +
                       ", one per profile loop (the outer loop, then the holes), got " + std::to_string(list->size()));
      for (std::size_t l = 0; l < n; ++l) {
        const std::string item = lp + "/" + std::to_string(l);
        given.push_back(p.string((*list)[l], item));
        if (given.back().empty()) p.fail(item, "must not be empty");
        for (std::size_t k = 0; k < l; ++k)
          if (given[k] == given[l]) p.fail(item, "loop '" + given[l] + "' is named twice; a cap's loops are different loops");
      }
    }
    const auto found = cap_index_.find(name);
    if (found == cap_index_.end()) {
      Cap c{name, v, key == "source_cap", {}, {}};
      for (std::size_t l = 0; l < n; ++l) {
        c.loops.push_back(given.empty() ? name + ", loop " + std::to_string(l) : given[l]);
        c.loop_pointers.push_back(given.empty() ? at : lp + "/" + std::to_string(l));
      }
      // Met first as a source: meshed by this volume's cap mesher; as a target: projected.
      (c.as_source ? c.meshed_by : c.projected_by) = v;
      caps_.push_back(std::move(c));
      cap_index_[name] = caps_.size() - 1;
      return caps_.size() - 1;
    }
    const Cap& c = caps_[found->second];
    if (c.loops.size() != n)
      p.fail(at, "cap '" + name + "' has " + std::to_string(c.loops.size()) + " loops in volume '" +
                     volumes_[c.volume].name + "' (" + volumes_[c.volume].at + "), this volume's profile " +
                     std::to_string(n));
    for (std::size_t l = 0; l < given.size(); ++l)
      if (given[l] != c.loops[l])
        p.fail(lp + "/" + std::to_string(l), "cap '" + name + "' has loop '" + c.loops[l] + "' here, as volume '" +
                                                 volumes_[c.volume].name + "' names it (" + c.loop_pointers[l] +
                                                 "); a shared cap has the same loops in the same order");
    return found->second;
  }

  // Interval matching: an edge per volume loop (its node count) and per volume (its layers);
  // loops of one name share a count, and so do the layers of volumes that share a side.
  void choose_counts() {
    std::map<std::pair<std::string, std::string>, std::size_t> side_volume;
    for (std::size_t i = 0; i < volumes_.size(); ++i) {
      Volume& v = volumes_[i];
      const Case_file_parser& p = v.parser;
      const Profile_sweep_3& s = v.file.sweep;
      const bool even = caps_[v.source].meshed_by == i && !v.file.structured_cap;
      for (std::size_t l = 0; l < s.source.loops.size(); ++l) {
        const std::string field = v.at + "/profile" + (l == 0 ? std::string("/outer") : "/holes/" + std::to_string(l - 1));
        const auto lengths = piece_lengths(s, l);
        double length = 0;
        std::size_t fixed = 0, free = 0;
        for (std::size_t c = 0; c < lengths.size(); ++c) {
          length += lengths[c];
          const std::size_t n = given_segments(s, l, c);
          if (n > 0) fixed += n;
          else ++free;
        }
        if (free > 0 && !(v.element_size > 0))
          p.fail(field, "has pieces without segments and the volume no element size (its own element_size, the "
                        "assembly's or its unstructured mesher's)");
        const double ideal = free > 0 ? length / v.element_size : length;
        if (free > 0 && !(ideal <= max_count))
          p.fail(field, "its length over the element size asks for more than 10^7 segments");
        const std::size_t e = im_.add_edge(field + p.label(), ideal);
        if (free == 0) im_.fix(e, fixed);
        im_.set_minimum(e, std::max<std::size_t>({fixed + free, 3, even ? std::size_t(4) : std::size_t(0)}));
        if (even) im_.require_even(e);
        v.loop_edges.push_back(e);
        for (const std::string& name : {caps_[v.source].loops[l], caps_[v.target].loops[l]}) {
          const auto [it, first] = loop_edge_.emplace(name, e);
          if (!first && it->second != e) im_.match(it->second, e, "both run along loop '" + name + "'");
        }
      }
      const double path_length = s.path.length();
      if (!v.file.levels_given && !(v.element_size > 0))
        p.fail(v.at + "/layers", "missing; give layers or levels, or an element size to choose them by");
      const double ideal = v.file.levels_given ? path_length : path_length / v.element_size;
      if (!v.file.levels_given && !(ideal <= max_count))
        p.fail(v.at + "/path", "its length over the element size asks for more than 10^7 layers");
      v.layer_edge = im_.add_edge(v.levels_pointer + p.label(), ideal);
      if (v.file.levels_given) im_.fix(v.layer_edge, std::size_t(s.levels.layers()));
      // A side is keyed by its (source, target) loops, as in Assembly_3.
      for (std::size_t l = 0; l < s.source.loops.size(); ++l) {
        const std::string& from = caps_[v.source].loops[l];
        const std::string& to = caps_[v.target].loops[l];
        const std::string where = caps_[v.target].volume == i ? caps_[v.target].loop_pointers[l] : v.at + "/target_cap";
        if (from == to)
          p.fail(where, "loop '" + from + "' is both source and target loop " + std::to_string(l) +
                            "; a linking side runs between two different loops");
        const auto back = side_volume.find({to, from});
        if (back != side_volume.end())
          p.fail(where, "volume '" + volumes_[back->second].name + "' sweeps the side between loops '" + to + "' and '" +
                            from + "' from '" + to + "'; the volumes that share a side sweep it one way");
        const auto [it, first] = side_volume.emplace(std::make_pair(from, to), i);
        if (!first)
          im_.match(volumes_[it->second].layer_edge, v.layer_edge,
                    "both sweep the side between loops '" + from + "' and '" + to + "'");
      }
    }
    try {
      counts_ = im_.solve(1.0);  // lengths are in element sizes
    } catch (const Sweep_error& e) {
      top_.fail_whole(e.what());
    }
    for (Volume& v : volumes_) {
      Profile_sweep_3& s = v.file.sweep;
      for (std::size_t l = 0; l < s.source.loops.size(); ++l) {
        std::vector<std::size_t> n;
        for (std::size_t c = 0; c < s.source.loops[l].size(); ++c) n.push_back(given_segments(s, l, c));
        n = piece_counts(piece_lengths(s, l), n, counts_[v.loop_edges[l]]);
        s.source.loops[l] = with_counts(s.source.loops[l], n);
        if (same_pieces(s, l)) s.target->loops[l] = with_counts(s.target->loops[l], n);
      }
      s.even_loops = false;  // the matching made the counts even where a cap mesher needs it
      if (!v.file.levels_given) s.levels = Level_distribution::uniform(int(counts_[v.layer_edge]));
    }
  }

  // Whether the target profile's loop l has the source's pieces (else the sweep reports it).
  static bool same_pieces(const Profile_sweep_3& s, std::size_t l) {
    return s.target && l < s.target->loops.size() && s.target->loops[l].size() == s.source.loops[l].size();
  }
  // Piece lengths as the sweep counts them: the mean of the two ends, scaled.
  static std::vector<double> piece_lengths(const Profile_sweep_3& s, std::size_t l) {
    const double k0 = s.scale ? s.scale(0) : 1.0, k1 = s.scale ? s.scale(1) : 1.0;
    std::vector<double> out;
    for (std::size_t c = 0; c < s.source.loops[l].size(); ++c) {
      const Profile_piece& a = s.source.loops[l].pieces()[c];
      const Profile_piece& b = same_pieces(s, l) ? s.target->loops[l].pieces()[c] : a;
      out.push_back(0.5 * (k0 * a.length() + k1 * b.length()));
    }
    return out;
  }
  static std::size_t given_segments(const Profile_sweep_3& s, std::size_t l, std::size_t c) {
    const std::size_t a = s.source.loops[l].pieces()[c].nodes.segments;
    return same_pieces(s, l) ? std::max(a, s.target->loops[l].pieces()[c].nodes.segments) : a;
  }
  // `total` segments over the pieces: the given counts kept (n[c] > 0), the rest shared by
  // length, rounded by largest remainder, at least one each.
  static std::vector<std::size_t> piece_counts(const std::vector<double>& length, std::vector<std::size_t> n,
                                               std::size_t total) {
    std::size_t fixed = 0;
    double free_length = 0;
    std::vector<std::size_t> free;
    for (std::size_t c = 0; c < n.size(); ++c)
      if (n[c] > 0) fixed += n[c];
      else { free.push_back(c); free_length += length[c]; }
    if (free.empty()) return n;
    const std::size_t rest = total - fixed;  // at least free.size(): the matching's minimum
    std::vector<double> ideal(n.size(), 0);
    std::size_t sum = 0;
    for (std::size_t c : free) {
      ideal[c] = double(rest) * length[c] / free_length;
      n[c] = std::max<std::size_t>(1, std::size_t(std::floor(ideal[c])));
      sum += n[c];
    }
    while (sum != rest) {
      std::size_t best = npos;
      for (std::size_t c : free)
        if (sum < rest ? (best == npos || ideal[c] - n[c] > ideal[best] - n[best])
                       : (n[c] > 1 && (best == npos || ideal[c] - n[c] < ideal[best] - n[best])))
          best = c;
      if (sum < rest) ++n[best], ++sum;
      else --n[best], --sum;
    }
    return n;
  }
  static Profile_loop with_counts(const Profile_loop& loop, const std::vector<std::size_t>& n) {
    std::vector<Profile_piece> pieces = loop.pieces();
    for (std::size_t c = 0; c < pieces.size(); ++c) pieces[c].nodes.segments = n[c];
    return Profile_loop(std::move(pieces));
  }

  static std::string text(const Point& p) {
    std::ostringstream s;
    s << "(" << p[0] << ", " << p[1] << ", " << p[2] << ")";
    return s.str();
  }
  static double distance(const Point& a, const Point& b) {
    return std::max({std::abs(a[0] - b[0]), std::abs(a[1] - b[1]), std::abs(a[2] - b[2])});
  }

  // Loop_use per cap loop. Each loop's node order is its first binding's; another binding
  // runs along it forwards or backwards (a hole is clockwise, the disk in it counter-
  // clockwise), as the positions say. Assembly_3 keys a side by its loops and needs both
  // caps of a volume to bind it alike, so each loop's order may be flipped as a whole: a
  // two-colouring over the sides.
  template <class Kernel>
  void bind_loops(Assembly_case<Kernel>& out) const {
    const auto points = [&](std::size_t v, bool source) {
      const auto& cap = source ? out.volumes[v].sweep.volume.source : out.volumes[v].sweep.volume.target;
      std::vector<std::vector<Point>> loops;
      for (const auto& loop : cap.loops) {
        loops.emplace_back();
        for (const auto& q : loop) {
          const auto x = cap.surface(q.x(), q.y());
          loops.back().push_back({CGAL::to_double(x.x()), CGAL::to_double(x.y()), CGAL::to_double(x.z())});
        }
      }
      return loops;
    };
    std::vector<std::vector<std::vector<Point>>> at(caps_.size());
    std::vector<double> tolerance(caps_.size(), 1e-6);
    for (std::size_t c = 0; c < caps_.size(); ++c) {
      at[c] = points(caps_[c].volume, caps_[c].as_source);
      for (const auto& loop : at[c])
        for (const Point& x : loop)
          for (double a : x) tolerance[c] = std::max(tolerance[c], 1e-6 * std::abs(a));
    }
    // Every other volume that uses a cap must see its loop nodes where its first volume does.
    for (std::size_t v = 0; v < volumes_.size(); ++v)
      for (const bool source : {true, false}) {
        const Volume& vol = volumes_[v];
        const std::size_t c = source ? vol.source : vol.target;
        if (caps_[c].volume == v && caps_[c].as_source == source) continue;
        const auto mine = points(v, source);
        for (std::size_t l = 0; l < mine.size(); ++l)
          for (std::size_t i = 0; i < mine[l].size(); ++i)
            if (i >= at[c][l].size() || distance(mine[l][i], at[c][l][i]) > tolerance[c])
              vol.parser.fail(vol.at + (source ? "/source_cap" : "/target_cap"),
                              "cap '" + caps_[c].name + "', loop '" + caps_[c].loops[l] + "': node " + std::to_string(i) +
                                  " lies at " + text(mine[l][i]) +
                                  (i < at[c][l].size() ? " in this volume but at " + text(at[c][l][i]) : std::string()) +
                                  " in volume '" + volumes_[caps_[c].volume].name +
                                  "'; the volumes that share a cap must put its loop nodes in the same places");
      }

    std::map<std::string, std::size_t> index;
    std::vector<std::pair<std::size_t, std::size_t>> first;  // per loop: its first (cap, cap loop)
    std::vector<std::vector<bool>> backwards(caps_.size());
    for (std::size_t c = 0; c < caps_.size(); ++c)
      for (std::size_t l = 0; l < caps_[c].loops.size(); ++l) {
        const std::string& name = caps_[c].loops[l];
        const auto [it, is_new] = index.emplace(name, out.loops.size());
        if (is_new) {
          out.loops.push_back(name);
          first.emplace_back(c, l);
          backwards[c].push_back(false);
          continue;
        }
        const auto [rc, rl] = first[it->second];
        const std::vector<Point>& r = at[rc][rl];
        const std::vector<Point>& b = at[c][l];
        const Case_file_parser& p = volumes_[caps_[c].volume].parser;
        const std::string where = caps_[c].loop_pointers[l];
        const std::string other = "cap '" + caps_[rc].name + "' of volume '" + volumes_[caps_[rc].volume].name + "' (" +
                                  caps_[rc].loop_pointers[rl] + ")";
        const std::size_t n = r.size();
        if (b.size() != n)
          p.fail(where, "loop '" + name + "' has " + std::to_string(b.size()) + " nodes here, " + std::to_string(n) +
                            " in " + other);
        const double tol = std::max(tolerance[c], tolerance[rc]);
        if (distance(b[0], r[0]) > tol)
          p.fail(where, "loop '" + name + "' starts at " + text(b[0]) + " in cap '" + caps_[c].name + "' but at " +
                            text(r[0]) + " in " + other + "; loops that share a name must start at the same node");
        const bool reversed = n > 1 && distance(b[1], r[1]) > tol;
        for (std::size_t i = 0; i < n; ++i) {
          const std::size_t j = reversed ? (n - i) % n : i;
          if (distance(b[i], r[j]) > tol)
            p.fail(where, "node " + std::to_string(i) + " of loop '" + name + "' lies at " + text(b[i]) + " in cap '" +
                              caps_[c].name + "', but the loop's node " + std::to_string(j) + " at " + text(r[j]) +
                              " in " + other + "; these are not the same loop");
        }
        backwards[c].push_back(reversed);
      }

    // flip[L]: loop L's order is its first binding's run backwards. A volume's loop l needs
    // backwards(source) ^ flip[from] == backwards(target) ^ flip[to].
    struct Edge { std::size_t to; bool parity; std::size_t volume, loop; };
    std::vector<std::vector<Edge>> graph(out.loops.size());
    for (std::size_t v = 0; v < volumes_.size(); ++v) {
      const Volume& vol = volumes_[v];
      for (std::size_t l = 0; l < caps_[vol.source].loops.size(); ++l) {
        const std::size_t a = index.at(caps_[vol.source].loops[l]), b = index.at(caps_[vol.target].loops[l]);
        const bool parity = backwards[vol.source][l] != backwards[vol.target][l];
        graph[a].push_back({b, parity, v, l});
        graph[b].push_back({a, parity, v, l});
      }
    }
    std::vector<int> flip(out.loops.size(), -1);
    for (std::size_t seed = 0; seed < flip.size(); ++seed) {
      if (flip[seed] >= 0) continue;
      flip[seed] = 0;
      std::queue<std::size_t> queue;
      queue.push(seed);
      while (!queue.empty()) {
        const std::size_t a = queue.front();
        queue.pop();
        for (const Edge& e : graph[a]) {
          const int want = flip[a] ^ int(e.parity);
          if (flip[e.to] < 0) {
            flip[e.to] = want;
            queue.push(e.to);
          } else if (flip[e.to] != want) {
            const Volume& vol = volumes_[e.volume];
            vol.parser.fail(vol.at + "/target_cap",
                            "the side from loop '" + caps_[vol.source].loops[e.loop] + "' to loop '" +
                                caps_[vol.target].loops[e.loop] +
                                "' would run along its loops against the direction the other volumes' sides give "
                                "them; check the loops' directions and starts");
          }
        }
      }
    }
    for (std::size_t c = 0; c < caps_.size(); ++c) {
      typename Assembly_case<Kernel>::Cap cap{caps_[c].name, {}, caps_[c].meshed_by, caps_[c].projected_by};
      for (std::size_t l = 0; l < caps_[c].loops.size(); ++l) {
        const std::size_t loop = index.at(caps_[c].loops[l]);
        cap.uses.push_back({loop, backwards[c][l] != bool(flip[loop])});
      }
      out.caps.push_back(std::move(cap));
    }
  }

  Case_file_parser top_;
  Case_header header_;
  double element_size_ = 0;
  const json* mesher_ = nullptr;
  std::vector<Cap> caps_;
  std::map<std::string, std::size_t> cap_index_;
  std::vector<Volume> volumes_;
  Interval_matching im_;
  std::map<std::string, std::size_t> loop_edge_;  // per loop name: the first edge along it
  std::vector<std::size_t> counts_;
};

// Whether two quad meshes have one connectivity: vertex v of one is vertex v of the other.
template <class Kernel>
bool same_connectivity(const Quad_mesh<Kernel>& a, const Quad_mesh<Kernel>& b) {
  if (a.number_of_vertices() != b.number_of_vertices() || a.number_of_faces() != b.number_of_faces() ||
      a.number_of_removed_vertices() != b.number_of_removed_vertices())
    return false;
  for (auto f : a.faces()) {
    if (!b.has_valid_index(f) || b.is_removed(f)) return false;
    auto x = a.halfedge(f), y = b.halfedge(f);
    for (int i = 0; i < 4; ++i, x = a.next(x), y = b.next(y))
      if (a.target(x) != b.target(y)) return false;
  }
  return true;
}

} // namespace
} // namespace internal

template <class Kernel>
Assembly_case<Kernel> parse_assembly(const nlohmann::json& j, const std::string& source_name) {
  internal::Assembly_file_parser parser(source_name);
  parser.read(j);
  return parser.build<Kernel>();
}

template <class Kernel>
Assembly_case<Kernel> read_assembly_file(const std::string& path) {
  return parse_assembly<Kernel>(internal::read_json_file(path), path);
}

namespace internal {

template <class Kernel>
Assembly_3<Kernel> make_assembly(const Assembly_case<Kernel>& a) {
  constexpr std::size_t npos = Assembly_case<Kernel>::npos;
  const auto where = [&](std::size_t v, const std::string& key) {
    return a.source + ": " + a.volumes[v].pointer + key + " (volume '" + a.volumes[v].sweep.name + "'): ";
  };
  std::vector<std::shared_ptr<const Quad_mesh<Kernel>>> meshes(a.caps.size());
  for (std::size_t c = 0; c < a.caps.size(); ++c)
    if (a.caps[c].meshed_by != npos) {
      try {
        meshes[c] = std::make_shared<const Quad_mesh<Kernel>>(mesh_source_cap(a.volumes[a.caps[c].meshed_by].sweep));
      } catch (const Sweep_error& e) {
        throw Sweep_error(e.code(), where(a.caps[c].meshed_by, "/source_cap") + "meshing cap '" + a.caps[c].name +
                                        "': " + e.what());
      }
    }
  // The mesh each cap will carry, followed through the projections in meshing order.
  std::vector<std::size_t> origin(a.caps.size(), npos);
  for (std::size_t c = 0; c < a.caps.size(); ++c)
    if (meshes[c]) origin[c] = c;
  for (std::size_t v = 0; v < a.volumes.size(); ++v) {
    const auto& vol = a.volumes[v];
    const std::size_t s = origin[vol.source_cap], t = origin[vol.target_cap];
    if (s == npos) continue;  // Assembly_3 names the missing source mesh
    if (t == npos) {
      if (a.caps[vol.target_cap].projected_by == v) origin[vol.target_cap] = s;
    } else if (s != t && !same_connectivity<Kernel>(*meshes[s], *meshes[t])) {
      const auto describe = [&](std::size_t c, std::size_t o) {
        return "cap '" + a.caps[c].name + "' (" +
               (o == c ? "meshed as the source of volume '" + a.volumes[a.caps[c].meshed_by].sweep.name + "'"
                       : "the mesh of cap '" + a.caps[o].name + "' carried over") +
               ", " + std::to_string(meshes[o]->number_of_faces()) + " quads)";
      };
      throw Sweep_error(Error_code::parse_error,
                        where(v, "/target_cap") + describe(vol.target_cap, t) + " and this volume's source " +
                            describe(vol.source_cap, s) +
                            " have different meshes; a volume's target cap must carry its source cap's mesh");
    }
  }
  try {
    Assembly_3<Kernel> assembly;
    for (const auto& name : a.loops) assembly.add_loop(name);
    for (std::size_t c = 0; c < a.caps.size(); ++c) {
      if (meshes[c])
        assembly.add_cap(a.caps[c].name, *meshes[c], a.volumes[a.caps[c].meshed_by].sweep.volume.source.loops,
                         a.caps[c].uses);
      else
        assembly.add_cap(a.caps[c].name, a.caps[c].uses);
    }
    for (const auto& v : a.volumes) assembly.add_volume(v.sweep.name, v.sweep.volume, v.source_cap, v.target_cap);
    return assembly;
  } catch (const Sweep_error& e) {
    throw Sweep_error(e.code(), a.source + ": " + e.what());
  }
}

} // namespace internal

#define SWEEP_MESH_INSTANTIATE(K)                                                                                    \
  template Assembly_case<K> parse_assembly<K>(const nlohmann::json&, const std::string&);                            \
  template Assembly_case<K> read_assembly_file<K>(const std::string&);                                               \
  template Assembly_3<K> internal::make_assembly<K>(const Assembly_case<K>&);
SWEEP_MESH_INSTANTIATE(CGAL::Epick)
#undef SWEEP_MESH_INSTANTIATE

} // namespace Sweep_mesher_3
