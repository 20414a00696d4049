// SPDX-License-Identifier: GPL-3.0-or-later
// The case-file vocabulary: small expressions compiled into closures, and the JSON of paths,
// profiles, laws, levels and meshers read into a Profile_sweep_3 (Case_file_parser.h).
#include "Case_file_parser.h"

#include <cctype>
#include <charconv>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace Sweep_mesher_3 {
namespace internal {
namespace {

using json = nlohmann::json;

double pi() { return std::acos(-1.0); }

// ---- Small expressions: numbers, the given variables, pi, e, + - * / ^, parentheses, and
// the functions below. Compiled once into closures; evaluation does the operations in the
// order C++ would, so "1 - 0.3*cos(2*phi)" gives the same bits as the same C++ expression.

struct Case_expression_error {
  std::size_t position;  // 0-based character index
  std::string message;
};

class Case_expression_parser {
public:
  Case_expression_parser(const std::string& text, const std::vector<std::string>& variables)
    : text_(text), variables_(variables) {}

  Case_function parse() {
    Case_function f = sum();
    skip_space();
    if (at_ < text_.size()) fail(at_, "unexpected '" + std::string(1, text_[at_]) + "'");
    return f;
  }

private:
  [[noreturn]] static void fail(std::size_t where, const std::string& message) {
    throw Case_expression_error{where, message};
  }
  void skip_space() {
    while (at_ < text_.size() && std::isspace(static_cast<unsigned char>(text_[at_]))) ++at_;
  }
  bool accept(char c) {
    skip_space();
    if (at_ < text_.size() && text_[at_] == c) {
      ++at_;
      return true;
    }
    return false;
  }

  Case_function sum() {
    Case_function f = product();
    for (;;) {
      if (accept('+')) {
        Case_function g = product();
        f = [f, g](const double* x) { return f(x) + g(x); };
      } else if (accept('-')) {
        Case_function g = product();
        f = [f, g](const double* x) { return f(x) - g(x); };
      } else {
        return f;
      }
    }
  }
  Case_function product() {
    Case_function f = unary();
    for (;;) {
      if (accept('*')) {
        Case_function g = unary();
        f = [f, g](const double* x) { return f(x) * g(x); };
      } else if (accept('/')) {
        Case_function g = unary();
        f = [f, g](const double* x) { return f(x) / g(x); };
      } else {
        return f;
      }
    }
  }
  // -x^2 is -(x^2); 2^-1 is allowed; ^ is right-associative.
  Case_function unary() {
    const Depth guard(*this);
    if (accept('-')) {
      Case_function g = unary();
      return [g](const double* x) { return -g(x); };
    }
    if (accept('+')) return unary();
    Case_function base = primary();
    if (accept('^')) {
      Case_function exponent = unary();
      return [base, exponent](const double* x) { return std::pow(base(x), exponent(x)); };
    }
    return base;
  }
  Case_function primary() {
    skip_space();
    if (at_ >= text_.size()) fail(at_, "unexpected end; expected a number, a name or '('");
    const char c = text_[at_];
    if (std::isdigit(static_cast<unsigned char>(c)) || c == '.') {
      double value = 0;
      const auto r = std::from_chars(text_.data() + at_, text_.data() + text_.size(), value);
      if (r.ec != std::errc()) fail(at_, "malformed number");
      at_ = std::size_t(r.ptr - text_.data());
      return [value](const double*) { return value; };
    }
    if (std::isalpha(static_cast<unsigned char>(c)) || c == '_') return name();
    if (accept('(')) {
      Case_function f = sum();
      if (!accept(')')) fail(at_, "expected ')'");
      return f;
    }
    fail(at_, "unexpected '" + std::string(1, c) + "'; expected a number, a name or '('");
  }
  Case_function name() {
    const std::size_t start = at_;
    while (at_ < text_.size() && (std::isalnum(static_cast<unsigned char>(text_[at_])) || text_[at_] == '_')) ++at_;
    const std::string id = text_.substr(start, at_ - start);
    if (accept('(')) return call(id, start);
    for (std::size_t i = 0; i < variables_.size(); ++i)
      if (variables_[i] == id) return [i](const double* x) { return x[i]; };
    if (id == "pi") return [](const double*) { return pi(); };
    if (id == "e") return [](const double*) { return std::exp(1.0); };
    std::string vars;
    for (const auto& v : variables_) vars += (vars.empty() ? "" : ", ") + v;
    fail(start, "unknown name '" + id + "'; the variables here are " + vars + ", the constants pi and e");
  }
  Case_function call(const std::string& id, std::size_t start) {
    std::vector<Case_function> a;
    if (!accept(')')) {
      do a.push_back(sum());
      while (accept(','));
      if (!accept(')')) fail(at_, "expected ',' or ')'");
    }
    using F1 = double (*)(double);
    using F2 = double (*)(double, double);
    static const std::pair<const char*, F1> one[] = {
      {"sin", [](double x) { return std::sin(x); }},   {"cos", [](double x) { return std::cos(x); }},
      {"tan", [](double x) { return std::tan(x); }},   {"asin", [](double x) { return std::asin(x); }},
      {"acos", [](double x) { return std::acos(x); }}, {"atan", [](double x) { return std::atan(x); }},
      {"exp", [](double x) { return std::exp(x); }},   {"log", [](double x) { return std::log(x); }},
      {"sqrt", [](double x) { return std::sqrt(x); }}, {"abs", [](double x) { return std::abs(x); }}};
    static const std::pair<const char*, F2> two[] = {
      {"atan2", [](double y, double x) { return std::atan2(y, x); }},
      {"pow", [](double x, double y) { return std::pow(x, y); }},
      {"min", [](double x, double y) { return std::min(x, y); }},
      {"max", [](double x, double y) { return std::max(x, y); }}};
    const auto arity = [&](std::size_t n) {
      if (a.size() != n)
        fail(start, id + " takes " + std::to_string(n) + (n == 1 ? " argument" : " arguments") + ", got " +
                        std::to_string(a.size()));
    };
    for (const auto& [n, f] : one)
      if (id == n) {
        arity(1);
        return [f = f, g = a[0]](const double* x) { return f(g(x)); };
      }
    for (const auto& [n, f] : two)
      if (id == n) {
        arity(2);
        return [f = f, g = a[0], h = a[1]](const double* x) { return f(g(x), h(x)); };
      }
    fail(start, "unknown function '" + id +
                    "'; the functions are sin, cos, tan, asin, acos, atan, exp, log, sqrt, abs, atan2, pow, min, max");
  }

  // Bounds the recursion on inputs like "((((...": an error, not a stack overflow.
  struct Depth {
    Case_expression_parser& p;
    explicit Depth(Case_expression_parser& parser) : p(parser) {
      if (++p.depth_ > 200) fail(p.at_, "nested too deeply");
    }
    ~Depth() { --p.depth_; }
  };

  const std::string& text_;
  const std::vector<std::string>& variables_;
  std::size_t at_ = 0;
  int depth_ = 0;
};

} // namespace

// ---- The case file's vocabulary

Case_file_data Case_file_parser::parse(const json& root) const {
  expect_object(root, "");
  if (root.contains("volumes"))
    fail("/volumes", "this file describes an assembly of sweep volumes; read it with read_assembly_file "
                     "(sweep_mesh/read_assembly_file.h)");
  only_keys(root, "",
            {"$schema", "name", "about", "path", "initial_normal", "profile", "target_profile", "blend", "blend_by",
             "scale", "twist", "caps", "element_size", "even_loops", "layers", "levels", "mesher", "edge_nodes",
             "paper_hexes", "frame_samples"});
  Case_file_data f;
  read_title(root, f.header);
  volume(root, "", nullptr, false, f);
  read_choices(root, f.header);
  return f;
}

void Case_file_parser::read_title(const json& root, Case_header& header) const {
  if (const json* j = find(root, "name")) {
    header.name = string(*j, "/name");
    if (header.name.empty()) fail("/name", "must not be empty");
  } else {
    header.name = std::filesystem::path(source_).stem().string();
  }
  if (const json* j = find(root, "about")) header.about = string(*j, "/about");
}

void Case_file_parser::read_choices(const json& root, Case_header& header) const {
  if (const json* j = find(root, "edge_nodes")) {
    const std::string e = choice(*j, "/edge_nodes", {"follow", "equidistant", "parameter"});
    header.edge_nodes = e == "follow"        ? Edge_nodes::follow
                        : e == "equidistant" ? Edge_nodes::equidistant
                                             : Edge_nodes::parameter;
  }
  if (const json* j = find(root, "paper_hexes"))
    header.paper_hexes = std::size_t(integer(*j, "/paper_hexes", 0, max_integer));
}

void Case_file_parser::volume(const json& j, const std::string& at,
                              const std::pair<const json*, std::string>* default_mesher, bool levels_optional,
                              Case_file_data& f) const {
  Profile_sweep_3& s = f.sweep;
  f.at = at;
  s.path = path(need(j, at, "path"), child(at, "path"), std::nullopt);
  if (const json* v = find(j, "initial_normal")) s.initial_normal = vector3(*v, child(at, "initial_normal"));
  const json* cap_json = find(j, "caps");
  std::optional<Triangulated_cap> source_mesh;
  if (cap_json) {
    only_keys(*cap_json, child(at, "caps"),
              {"source_height", "target_height", "source_surface", "target_surface", "source_mesh", "target_mesh"});
    if (const json* m = find(*cap_json, "source_mesh")) source_mesh = triangulated_cap(*m, child(child(at, "caps"), "source_mesh"));
  }
  if (source_mesh) {
    if (find(j, "profile"))
      fail(child(at, "profile"), "give either a profile or caps/source_mesh, whose boundary is the profile, not both");
    f.profile_pointer = child(child(at, "caps"), "source_mesh");
    s.source = build(f.profile_pointer, [&] { return source_mesh->profile(); });
  } else {
    f.profile_pointer = child(at, "profile");
    s.source = profile(need(j, at, "profile"), child(at, "profile"), false);
  }
  if (const json* v = find(j, "target_profile")) s.target = profile(*v, child(at, "target_profile"), true);
  if (const json* v = find(j, "blend")) {
    if (!s.target) fail(child(at, "blend"), "a blend law needs a target_profile");
    s.blend = law(*v, child(at, "blend"));
  }
  if (const json* v = find(j, "blend_by")) {
    const std::string bp = child(at, "blend_by");
    if (!s.target) fail(bp, "a blend correspondence needs a target_profile");
    s.blend_by = choice(*v, bp, {"piece", "arc_length"}) == "piece" ? Blend_by::piece : Blend_by::arc_length;
  }
  if (s.target) check_blend_counts(s, at);
  if (const json* v = find(j, "scale")) s.scale = law(*v, child(at, "scale"));
  if (const json* v = find(j, "twist")) s.twist = twist(*v, child(at, "twist"));
  if (cap_json) caps(*cap_json, child(at, "caps"), source_mesh, f);
  f.levels_given = find(j, "layers") || find(j, "levels");
  if (f.levels_given || !levels_optional) s.levels = levels(j, at);
  if (const json* v = find(j, "frame_samples"))
    s.frame_samples = std::size_t(integer(*v, child(at, "frame_samples"), 1, max_count));

  if (const json* m = find(j, "mesher")) {
    f.mesher_pointer = child(at, "mesher");
    mesher(*m, f.mesher_pointer, f);
  } else if (default_mesher && default_mesher->first) {
    f.mesher_pointer = default_mesher->second;
    mesher(*default_mesher->first, f.mesher_pointer, f);
  } else {
    need(j, at, "mesher");
  }
  s.element_size = f.structured_cap ? 0.0 : f.element_size;
  f.element_size_pointer = f.structured_cap ? child(at, "element_size") : f.mesher_pointer + "/unstructured/element_size";
  if (const json* v = find(j, "element_size")) {
    f.element_size_pointer = child(at, "element_size");
    s.element_size = positive(*v, f.element_size_pointer);
  }
  s.even_loops = !f.structured_cap;
  if (const json* v = find(j, "even_loops")) s.even_loops = boolean(*v, child(at, "even_loops"));
}

// The loops that cannot blend, named by their place in the file: by piece with other pieces, or
// by arc length with other totals of segments given in full at both ends (Blend_by's rule; the
// sweep's own checks catch the rest, naming the loop).
void Case_file_parser::check_blend_counts(const Profile_sweep_3& s, const std::string& at) const {
  const auto loops = std::min(s.source.loops.size(), s.target->loops.size());
  for (std::size_t l = 0; l < loops; ++l) {
    const std::string loop = l == 0 ? std::string("outer") : "holes/" + std::to_string(l - 1);
    const std::string where = child(child(at, "target_profile"), loop), source_where = child(child(at, "profile"), loop);
    const auto& a = s.source.loops[l].pieces();
    const auto& b = s.target->loops[l].pieces();
    if (s.blend_by == Blend_by::piece) {
      if (a.size() != b.size())
        fail(child(at, "blend_by"), "\"piece\" needs as many pieces at both ends, but " + source_where + " has " +
                                        std::to_string(a.size()) + " and " + where + " " + std::to_string(b.size()));
      continue;
    }
    if (s.blend_by == Blend_by::automatic && a.size() == b.size()) continue;
    const auto total = [](const std::vector<Profile_piece>& pieces) {
      std::size_t n = 0;
      for (const auto& piece : pieces) {
        if (piece.nodes.segments == 0) return std::size_t(0);
        n += piece.nodes.segments;
      }
      return n;
    };
    const std::size_t na = total(a), nb = total(b);
    if (na > 0 && nb > 0 && na != nb)
      fail(where, "has " + std::to_string(nb) + " segments in all, " + source_where + " " + std::to_string(na) +
                      "; blended by arc length, a loop has one count: give segments in one profile only, or the "
                      "same total in both");
  }
}

double Case_file_parser::radians(double degrees) { return degrees / 180 * pi(); }

std::pair<std::string, const json*> Case_file_parser::one_of(const json& j, const std::string& pointer,
                                                             const Keys& keys) const {
  only_keys(j, pointer, keys);
  if (j.size() != 1) {
    std::string got;
    for (auto it = j.begin(); it != j.end(); ++it) got += (got.empty() ? "" : ", ") + it.key();
    fail(pointer, "expected exactly one of " + join(keys) + ", got " + (got.empty() ? "an empty object" : got));
  }
  return {j.begin().key(), &j.begin().value()};
}

long long Case_file_parser::integer(const json& j, const std::string& pointer, long long least, long long most) const {
  if (!j.is_number_integer()) fail(pointer, "expected an integer, got " + (j.is_number() ? j.dump() : kind(j)));
  if (j.is_number_unsigned() && j.get<std::uint64_t>() > std::uint64_t(most))
    fail(pointer, "must be at most " + std::to_string(most) + ", got " + j.dump());
  const long long v = j.get<long long>();
  if (v < least) fail(pointer, "must be at least " + std::to_string(least) + ", got " + j.dump());
  if (v > most) fail(pointer, "must be at most " + std::to_string(most) + ", got " + j.dump());
  return v;
}

Case_function Case_file_parser::expression(const json& j, const std::string& pointer,
                                           const std::vector<std::string>& variables) const {
  const std::string text = string(j, pointer);
  try {
    return Case_expression_parser(text, variables).parse();
  } catch (const Case_expression_error& e) {
    fail(pointer, "in \"" + text + "\" at character " + std::to_string(e.position + 1) + ": " + e.message);
  }
}

// ---- Paths

auto Case_file_parser::start_point(const json& j, const std::string& pointer, const std::string& key,
                                  const std::optional<P3>& previous_end) const -> P3 {
  if (const json* v = find(j, key)) return point3(*v, child(pointer, key));
  if (!previous_end) fail(child(pointer, key), "missing");
  return *previous_end;
}

Sweep_path Case_file_parser::path(const json& j, const std::string& pointer, const std::optional<P3>& previous_end,
                                  int depth) const {
  if (depth > 32) fail(pointer, "composite paths nested more than 32 deep");
  const auto [key, body] = one_of(j, pointer, {"segment", "arc", "helix", "spline", "composite"});
  const std::string at = child(pointer, key);
  const json& b = *body;
  if (key == "segment") {
    only_keys(b, at, {"from", "to"});
    const P3 from = start_point(b, at, "from", previous_end), to = point3(need(b, at, "to"), child(at, "to"));
    return build(at, [&] { return Sweep_path::segment(from, to); });
  }
  if (key == "arc") {
    only_keys(b, at, {"centre", "start", "axis", "angle_degrees"});
    const P3 centre = point3(need(b, at, "centre"), child(at, "centre"));
    const P3 start = start_point(b, at, "start", previous_end);
    const V3 axis = vector3(need(b, at, "axis"), child(at, "axis"));
    const double angle = degrees(need(b, at, "angle_degrees"), child(at, "angle_degrees"));
    return build(at, [&] { return Sweep_path::arc(centre, start, axis, angle); });
  }
  if (key == "helix") {
    only_keys(b, at, {"axis_point", "axis", "start", "pitch", "angle_degrees"});
    const P3 axis_point = point3(need(b, at, "axis_point"), child(at, "axis_point"));
    const V3 axis = vector3(need(b, at, "axis"), child(at, "axis"));
    const P3 start = start_point(b, at, "start", previous_end);
    const double pitch = number(need(b, at, "pitch"), child(at, "pitch"));
    const double angle = degrees(need(b, at, "angle_degrees"), child(at, "angle_degrees"));
    return build(at, [&] { return Sweep_path::helix(axis_point, axis, start, pitch, angle); });
  }
  if (key == "spline") {
    only_keys(b, at, {"points", "closed"});
    const bool closed = find(b, "closed") ? boolean(*find(b, "closed"), child(at, "closed")) : false;
    const std::string pp = child(at, "points");
    const json& list = array(need(b, at, "points"), pp, closed ? 3 : 2, "points");
    std::vector<P3> points;
    for (std::size_t i = 0; i < list.size(); ++i) points.push_back(point3(list[i], child(pp, i)));
    return build(at, [&] { return closed ? Sweep_path::closed_spline(points) : Sweep_path::spline(points); });
  }
  const json& list = array(b, at, 1, "paths");
  std::vector<Sweep_path> pieces;
  for (std::size_t i = 0; i < list.size(); ++i)
    pieces.push_back(
        path(list[i], child(at, i), i == 0 ? previous_end : std::optional<P3>(pieces.back().point(1)), depth + 1));
  return build(at, [&] { return Sweep_path::composite(pieces); });
}

// ---- Profiles

Node_distribution Case_file_parser::distribution(const json& j, const std::string& pointer, bool target) const {
  if (j.is_number()) return Node_distribution::uniform(std::size_t(integer(j, pointer, 1, max_count)));
  if (j.is_string()) {
    if (j.get<std::string>() != "as_source")
      fail(pointer, "expected a segment count, an object or \"as_source\", got the string '" + j.get<std::string>() + "'");
    if (!target) fail(pointer, "\"as_source\" is only for the pieces of a target_profile");
    return Node_distribution::as_source();
  }
  if (!j.is_object()) fail(pointer, "expected a segment count, an object or \"as_source\", got " + kind(j));
  only_keys(j, pointer, {"count", "ratio", "spacing"});
  Node_distribution d;
  if (const json* v = find(j, "count")) d.segments = std::size_t(integer(*v, child(pointer, "count"), 1, max_count));
  if (const json* v = find(j, "ratio")) d.ratio = positive(*v, child(pointer, "ratio"));
  if (const json* v = find(j, "spacing"))
    d.spacing = choice(*v, child(pointer, "spacing"), {"arc_length", "parameter"}) == "parameter" ? Node_spacing::parameter
                                                                                                  : Node_spacing::arc_length;
  return d;
}

Node_distribution Case_file_parser::optional_distribution(const json& j, const std::string& pointer,
                                                          bool target) const {
  const json* v = find(j, "segments");
  return v ? distribution(*v, child(pointer, "segments"), target) : Node_distribution{};
}

std::function<double(double)> Case_file_parser::radius_function(const json& j, const std::string& pointer) const {
  if (j.is_number()) {
    const double r = positive(j, pointer);
    return [r](double) { return r; };
  }
  if (j.is_string()) {
    const Case_function f = expression(j, pointer, {"phi"});
    return [f](double phi) { return f(&phi); };
  }
  if (!j.is_object()) fail(pointer, "expected a number, an expression in phi or a Fourier series object, got " + kind(j));
  // c + sum a_k cos(k phi) + sum b_k sin(k phi), in the order written.
  only_keys(j, pointer, {"constant", "cos", "sin"});
  const json* constant = find(j, "constant");
  const double c = constant ? number(*constant, child(pointer, "constant")) : 0.0;
  std::vector<std::pair<double, double>> terms[2];
  const char* names[2] = {"cos", "sin"};
  for (int w = 0; w < 2; ++w)
    if (const json* list = find(j, names[w])) {
      const std::string lp = child(pointer, names[w]);
      array(*list, lp, 0, "[k, amplitude] pairs");
      for (std::size_t i = 0; i < list->size(); ++i) {
        const auto x = numbers<2>((*list)[i], child(lp, i));
        terms[w].emplace_back(x[0], x[1]);
      }
    }
  return [c, cos_terms = terms[0], sin_terms = terms[1]](double phi) {
    double r = c;
    for (const auto& [k, a] : cos_terms) r = r + a * std::cos(k * phi);
    for (const auto& [k, b] : sin_terms) r = r + b * std::sin(k * phi);
    return r;
  };
}

Profile_loop Case_file_parser::loop(const json& j, const std::string& pointer, bool target) const {
  const auto [key, body] = one_of(j, pointer, {"polygon", "circle", "ellipse", "polar", "pieces"});
  const std::string at = child(pointer, key);
  const json& b = *body;
  if (key == "polygon") {
    only_keys(b, at, {"vertices", "segments"});
    const std::string vp = child(at, "vertices");
    const json& list = array(need(b, at, "vertices"), vp, 3, "vertices");
    std::vector<P2> vertices;
    for (std::size_t i = 0; i < list.size(); ++i) vertices.push_back(point2(list[i], child(vp, i)));
    std::vector<Node_distribution> edges(vertices.size());
    if (const json* s = find(b, "segments")) {
      const std::string sp = child(at, "segments");
      if (s->is_array()) {
        if (s->size() != vertices.size())
          fail(sp, "expected " + std::to_string(vertices.size()) + " entries, one per edge, got " + std::to_string(s->size()));
        for (std::size_t i = 0; i < s->size(); ++i) edges[i] = distribution((*s)[i], child(sp, i), target);
      } else {
        edges.assign(vertices.size(), distribution(*s, sp, target));
      }
    }
    return build(at, [&] { return Profile_loop::polygon(vertices, edges); });
  }
  if (key == "circle") {
    only_keys(b, at, {"centre", "radius", "segments", "start_degrees"});
    const P2 centre = optional_centre(b, at);
    const double r = positive(need(b, at, "radius"), child(at, "radius"));
    const Node_distribution nodes = optional_distribution(b, at, target);
    const double start = optional_degrees(b, at, "start_degrees");
    return build(at, [&] { return Profile_loop({Profile_piece::circle(centre, r, nodes, start)}); });
  }
  if (key == "ellipse") {
    only_keys(b, at, {"centre", "a", "b", "rotation_degrees", "start_degrees", "segments"});
    const P2 centre = optional_centre(b, at);
    const double a = positive(need(b, at, "a"), child(at, "a")), bb = positive(need(b, at, "b"), child(at, "b"));
    const double rotation = optional_degrees(b, at, "rotation_degrees"), start = optional_degrees(b, at, "start_degrees");
    const Node_distribution nodes = optional_distribution(b, at, target);
    return build(at, [&] { return Profile_loop({Profile_piece::ellipse(centre, a, bb, nodes, rotation, start)}); });
  }
  if (key == "polar") {
    only_keys(b, at, {"centre", "r", "segments", "start_degrees"});
    const P2 centre = optional_centre(b, at);
    const auto r = radius_function(need(b, at, "r"), child(at, "r"));
    const Node_distribution nodes = optional_distribution(b, at, target);
    const double start = optional_degrees(b, at, "start_degrees");
    return build(at, [&] { return Profile_loop({Profile_piece::polar(centre, r, nodes, start)}); });
  }
  // A chain of segments and circular arcs; a segment after the first may leave out `from`.
  const json& list = array(b, at, 1, "pieces");
  std::vector<Profile_piece> pieces;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const std::string ip = child(at, i);
    const auto [piece_key, piece_body] = one_of(list[i], ip, {"segment", "arc"});
    const std::string pp = child(ip, piece_key);
    const json& pb = *piece_body;
    only_keys(pb, pp, piece_key == "segment" ? Keys{"from", "to", "segments"}
                                             : Keys{"centre", "radius", "from_degrees", "to_degrees", "segments"});
    const Node_distribution nodes = optional_distribution(pb, pp, target);
    if (piece_key == "segment") {
      P2 from;
      if (const json* v = find(pb, "from")) from = point2(*v, child(pp, "from"));
      else if (pieces.empty()) fail(child(pp, "from"), "missing");
      else from = pieces.back().end();
      const P2 to = point2(need(pb, pp, "to"), child(pp, "to"));
      if (from == to) fail(pp, "zero length: from and to are the same point");
      pieces.push_back(build(pp, [&] { return Profile_piece::segment(from, to, nodes); }));
    } else {
      const P2 centre = optional_centre(pb, pp);
      const double r = positive(need(pb, pp, "radius"), child(pp, "radius"));
      const double from = degrees(need(pb, pp, "from_degrees"), child(pp, "from_degrees"));
      const double to = degrees(need(pb, pp, "to_degrees"), child(pp, "to_degrees"));
      if (from == to) fail(pp, "the arc has zero length: from_degrees equals to_degrees");
      pieces.push_back(build(pp, [&] { return Profile_piece::arc(centre, r, from, to, nodes); }));
    }
  }
  return build(at, [&] { return Profile_loop(pieces); });
}

Profile Case_file_parser::profile(const json& j, const std::string& pointer, bool target) const {
  only_keys(j, pointer, {"outer", "holes"});
  Profile p(loop(need(j, pointer, "outer"), child(pointer, "outer"), target));
  if (const json* h = find(j, "holes")) {
    const std::string hp = child(pointer, "holes");
    array(*h, hp, 0, "loops");
    for (std::size_t i = 0; i < h->size(); ++i) p.loops.push_back(loop((*h)[i], child(hp, i), target));
  }
  return p;
}

// ---- Laws along t, cap heights, levels, meshing choices

Profile_sweep_3::Law Case_file_parser::law(const json& j, const std::string& pointer, bool in_degrees) const {
  const auto value = [in_degrees](double x) { return in_degrees ? radians(x) : x; };
  if (j.is_number()) {
    const double c = value(number(j, pointer));
    return [c](double) { return c; };
  }
  if (j.is_array()) {
    const auto x = numbers<2>(j, pointer);
    return linear_law(value(x[0]), value(x[1]));
  }
  if (j.is_string()) {
    const Case_function f = expression(j, pointer, {"t"});
    if (!in_degrees) return [f](double t) { return f(&t); };
    return [f](double t) { return radians(f(&t)); };
  }
  fail(pointer, "expected a number, [value at t = 0, value at t = 1] or an expression in t, got " + kind(j));
}

Profile_sweep_3::Law Case_file_parser::twist(const json& j, const std::string& pointer) const {
  only_keys(j, pointer, {"degrees"});
  const std::string dp = child(pointer, "degrees");
  const json& v = need(j, pointer, "degrees");
  if (v.is_number()) return linear_law(0, degrees(v, dp));
  return law(v, dp, true);
}

Profile_sweep_3::Height Case_file_parser::height(const json& j, const std::string& pointer) const {
  if (j.is_string()) {
    const Case_function f = expression(j, pointer, {"p", "q"});
    return [f](double p, double q) {
      const double x[2] = {p, q};
      return f(x);
    };
  }
  if (!j.is_object()) fail(pointer, "expected an expression in p and q or {\"poly\": [[coefficient, i, j], ...]}, got " + kind(j));
  only_keys(j, pointer, {"poly"});
  const std::string pp = child(pointer, "poly");
  const json& list = array(need(j, pointer, "poly"), pp, 1, "[coefficient, i, j] terms");
  struct Term {
    double c;
    long long i, j;
  };
  std::vector<Term> terms;
  for (std::size_t k = 0; k < list.size(); ++k) {
    const std::string tp = child(pp, k);
    if (!list[k].is_array() || list[k].size() != 3)
      fail(tp, "expected [coefficient, power of p, power of q], got " +
                   (list[k].is_array() ? "an array of " + std::to_string(list[k].size()) : kind(list[k])));
    terms.push_back({number(list[k][0], child(tp, 0)), integer(list[k][1], child(tp, 1), 0, 64),
                     integer(list[k][2], child(tp, 2), 0, 64)});
  }
  return [terms](double p, double q) {
    double h = 0;
    for (const Term& t : terms) {
      double v = t.c;
      for (long long n = 0; n < t.i; ++n) v *= p;
      for (long long n = 0; n < t.j; ++n) v *= q;
      h = h + v;
    }
    return h;
  };
}

void Case_file_parser::caps(const json& j, const std::string& pointer, const std::optional<Triangulated_cap>& source_mesh,
                            Case_file_data& f) const {
  for (const char* end : {"source", "target"}) {
    const std::string e = end;
    const bool source = e == "source";
    const Keys keys = {e + "_height", e + "_surface", e + "_mesh"};
    std::vector<std::string> given;
    for (const auto& k : keys)
      if (find(j, k)) given.push_back(k);
    if (given.size() > 1) fail(pointer, "give at most one of " + join(keys) + " for the " + e + " cap, got " + join(given));
    if (given.empty()) continue;
    const std::string at = child(pointer, given[0]);
    const json& v = *find(j, given[0]);
    Profile_cap cap;
    if (given[0] == keys[0]) {
      cap.height = height(v, at);
    } else {
      cap = given[0] == keys[1] ? cap_surface(v, at) : source ? source_mesh->cap() : triangulated_cap(v, at).cap();
      f.cap_pointers[source ? 0 : 1] = at;
    }
    lift_cap(f.sweep, source ? Sweep_end::source : Sweep_end::target, cap);
  }
}

auto Case_file_parser::control_net(const json& j, const std::string& pointer) const -> std::vector<std::vector<P3>> {
  const json& rows = array(j, pointer, 2, "rows of control points (along u)");
  std::vector<std::vector<P3>> net;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const std::string rp = child(pointer, i);
    const json& row = array(rows[i], rp, 2, "control points [p, q, h] (along v)");
    if (i > 0 && row.size() != net[0].size())
      fail(rp, "expected " + std::to_string(net[0].size()) + " control points like row 0, got " + std::to_string(row.size()));
    net.emplace_back();
    for (std::size_t k = 0; k < row.size(); ++k) net.back().push_back(point3(row[k], child(rp, k)));
  }
  return net;
}

Profile_cap Case_file_parser::cap_surface(const json& j, const std::string& pointer) const {
  const auto [key, body] = one_of(j, pointer, {"bezier", "nurbs"});
  const std::string at = child(pointer, key);
  const json& b = *body;
  if (key == "bezier") {
    only_keys(b, at, {"control"});
    const auto net = control_net(need(b, at, "control"), child(at, "control"));
    return build(at, [&] { return bezier_cap(net, "Bezier net"); });
  }
  only_keys(b, at, {"degrees", "knots", "control", "weights"});
  const auto net = control_net(need(b, at, "control"), child(at, "control"));
  const std::size_t counts[2] = {net.size(), net[0].size()};
  const char* direction[2] = {"u (rows of the net)", "v (points of a row)"};
  const std::string dp = child(at, "degrees"), kp = child(at, "knots");
  const json& dj = need(b, at, "degrees");
  if (!dj.is_array() || dj.size() != 2) fail(dp, "expected [degree along u, degree along v], got " + kind(dj));
  const json& kj = need(b, at, "knots");
  if (!kj.is_array() || kj.size() != 2) fail(kp, "expected [knots along u, knots along v], got " + kind(kj));
  int degree[2];
  std::vector<double> knots[2];
  for (std::size_t d = 0; d < 2; ++d) {
    degree[d] = int(integer(dj[d], child(dp, d), 1, 64));
    if (std::size_t(degree[d]) >= counts[d])
      fail(child(dp, d), "degree " + std::to_string(degree[d]) + " along " + direction[d] + " needs at least " +
                             std::to_string(degree[d] + 1) + " control points that way, got " + std::to_string(counts[d]));
    const std::string kd = child(kp, d);
    const json& list = array(kj[d], kd, 0, "knots");
    const std::size_t expected = counts[d] + std::size_t(degree[d]) + 1;
    if (list.size() != expected)
      fail(kd, "expected " + std::to_string(expected) + " knots along " + direction[d] + " (control points " +
                   std::to_string(counts[d]) + " + degree " + std::to_string(degree[d]) + " + 1), got " +
                   std::to_string(list.size()));
    for (std::size_t k = 0; k < list.size(); ++k) {
      knots[d].push_back(number(list[k], child(kd, k)));
      if (k > 0 && knots[d][k] < knots[d][k - 1])
        fail(child(kd, k), "the knots must not decrease: " + list[k].dump() + " after " + list[k - 1].dump());
    }
    if (!(knots[d][degree[d]] < knots[d][counts[d]]))
      fail(kd, "knots " + std::to_string(degree[d]) + " to " + std::to_string(counts[d]) +
                   " are equal: the net has no domain along " + direction[d]);
  }
  std::vector<std::vector<double>> weights(counts[0], std::vector<double>(counts[1], 1.0));
  if (const json* w = find(b, "weights")) {
    const std::string wp = child(at, "weights");
    if (!w->is_array() || w->size() != counts[0])
      fail(wp, "expected " + std::to_string(counts[0]) + " rows of weights like the control net, got " +
                   (w->is_array() ? "an array of " + std::to_string(w->size()) : kind(*w)));
    for (std::size_t i = 0; i < counts[0]; ++i) {
      const std::string rp = child(wp, i);
      const json& row = (*w)[i];
      if (!row.is_array() || row.size() != counts[1])
        fail(rp, "expected " + std::to_string(counts[1]) + " weights like the control net's row, got " +
                     (row.is_array() ? "an array of " + std::to_string(row.size()) : kind(row)));
      for (std::size_t k = 0; k < counts[1]; ++k) weights[i][k] = positive(row[k], child(rp, k));
    }
  }
  return build(at, [&] { return nurbs_cap(degree[0], degree[1], knots[0], knots[1], net, weights, "NURBS net"); });
}

Triangulated_cap Case_file_parser::triangulated_cap(const json& j, const std::string& pointer) const {
  const std::filesystem::path name = string(j, pointer);
  if (name.empty()) fail(pointer, "must not be empty");
  const std::string file = (name.is_absolute() ? name : std::filesystem::path(source_).parent_path() / name).string();
  return build(pointer, [&] { return Triangulated_cap::read(file); });
}

Level_distribution Case_file_parser::levels(const json& j, const std::string& pointer) const {
  const json* layers = find(j, "layers");
  const json* given = find(j, "levels");
  const std::string lp = child(pointer, "levels");
  if (layers && given) fail(lp, "give either layers or levels, not both");
  if (layers) return Level_distribution::uniform(int(integer(*layers, child(pointer, "layers"), 1, max_count)));
  if (!given) fail(child(pointer, "layers"), "missing; give layers or levels");
  const auto [key, body] = one_of(*given, lp, {"uniform", "geometric", "given"});
  const std::string at = child(lp, key);
  if (key == "uniform") return Level_distribution::uniform(int(integer(*body, at, 1, max_count)));
  if (key == "geometric") {
    only_keys(*body, at, {"layers", "ratio"});
    const int n = int(integer(need(*body, at, "layers"), child(at, "layers"), 1, max_count));
    const double ratio = positive(need(*body, at, "ratio"), child(at, "ratio"));
    return Level_distribution::geometric(n, ratio);
  }
  const json& list = array(*body, at, 2, "levels");
  std::vector<double> t;
  for (std::size_t i = 0; i < list.size(); ++i) t.push_back(number(list[i], child(at, i)));
  return build(at, [&] { return Level_distribution::given(t); });
}

void Case_file_parser::mesher(const json& j, const std::string& pointer, Case_file_data& f) const {
  const auto [key, body] = one_of(j, pointer, {"structured", "unstructured"});
  const std::string at = child(pointer, key);
  if (key == "unstructured") {
    only_keys(*body, at, {"element_size"});
    f.element_size = positive(need(*body, at, "element_size"), child(at, "element_size"));
    return;
  }
  only_keys(*body, at, {"corners"});
  if (f.sweep.source.loops.size() > 1) fail(at, "a structured cap needs a profile without holes");
  f.structured_cap = true;
  if (const json* c = find(*body, "corners")) {
    const std::string cp = child(at, "corners");
    if (!c->is_array() || c->size() != 4)
      fail(cp, "expected an array of 4 node indices, got " + (c->is_array() ? "an array of " + std::to_string(c->size()) : kind(*c)));
    for (std::size_t i = 0; i < 4; ++i) f.cap_corners[i] = std::size_t(integer((*c)[i], child(cp, i), 0, max_count));
    f.corners_given = true;
  }
}

nlohmann::json read_json_file(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw Sweep_error(Error_code::io_error, path + ": is a directory, not a case file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Sweep_error(Error_code::io_error, path + ": cannot open the case file");
  std::stringstream text;
  text << in.rdbuf();
  try {
    return nlohmann::json::parse(text.str());
  } catch (const nlohmann::json::exception& e) {  // parse_error, or out_of_range for 1e999
    // Drop nlohmann's "[json.exception.parse_error.101] " tag, keep "parse error at line..".
    std::string m = e.what();
    const std::size_t tag = m.find("] ");
    if (m.rfind("[json.exception.", 0) == 0 && tag != std::string::npos) m = m.substr(tag + 2);
    throw Sweep_error(Error_code::parse_error, path + ": " + m);
  }
}

} // namespace internal
} // namespace Sweep_mesher_3
