// SPDX-License-Identifier: GPL-3.0-or-later
// CGAL-style named parameters: `parameters::edge_nodes(Edge_nodes::equidistant).threads(2)`
// builds a pack that keeps each value with the caller's type; a function reads it with its
// default. A value of the wrong type stops the compilation with one static assertion that
// names the parameter and the type it takes. CGAL's own list cannot be extended, hence this one.
#ifndef SWEEP_MESHER_3_NAMED_PARAMETERS_H
#define SWEEP_MESHER_3_NAMED_PARAMETERS_H

#include <Sweep_mesher_3/Sweep_error.h>
#include <Sweep_mesher_3/Sweep_options.h>
#include <cmath>
#include <functional>
#include <limits>
#include <sstream>
#include <string>
#include <type_traits>
#include <utility>

namespace Sweep_mesher_3 {

/// \ingroup PkgSweepMesher3NamedParameters
/// The progress callback of `parameters::progress()`: told the step's name and the fraction
/// of it done, from 0 to 1. sweep() and Assembly_3::mesh() name the steps "target cap",
/// "linking sides", "layers" (with the fraction of the inner levels done), "hexahedra",
/// "quality" and "hex smoothing".
using Progress_callback = std::function<void(const std::string& step, double fraction)>;

namespace internal_np {

// What a parameter accepts. `accepts<T, D>()`: whether a value of type T can be given where the
// function's default has type D; `convert` turns an accepted value into a D, checking its range.
template <class E>
struct Enumeration {
  template <class T, class D>
  static constexpr bool accepts() { return std::is_same<T, E>::value; }
  template <class T, class D>
  static D convert(const T& value, const char*) { return value; }
};

struct Flag {
  template <class T, class D>
  static constexpr bool accepts() { return std::is_same<T, bool>::value; }
  template <class T, class D>
  static D convert(const T& value, const char*) { return value; }
};

// A count: any integer type; negative values and values the function's type cannot hold are
// refused at run time with the parameter's name.
struct Count {
  template <class T, class D>
  static constexpr bool accepts() { return std::is_integral<T>::value && !std::is_same<T, bool>::value; }
  template <class T, class D>
  static D convert(const T& value, const char* name) {
    using Wide = long double;
    if (Wide(value) < 0 || Wide(value) > Wide(std::numeric_limits<D>::max())) {
      std::ostringstream m;
      m << "named parameter " << name << "(" << +value << "): expected a count from 0 to "
        << +std::numeric_limits<D>::max();
      throw Sweep_error(Error_code::invalid_argument, m.str());
    }
    return D(value);
  }
};

// A real number: any arithmetic type but bool; NaN and infinities are refused.
struct Real {
  template <class T, class D>
  static constexpr bool accepts() { return std::is_arithmetic<T>::value && !std::is_same<T, bool>::value; }
  template <class T, class D>
  static D convert(const T& value, const char* name) {
    if (!std::isfinite(double(value)))
      throw Sweep_error(Error_code::invalid_argument,
                        std::string("named parameter ") + name + ": expected a finite number");
    return D(value);
  }
};

struct Callback {
  template <class T, class D>
  static constexpr bool accepts() { return std::is_constructible<Progress_callback, T>::value; }
  template <class T, class D>
  static D convert(const T& value, const char*) { return D(value); }
};

// A value of the function's own type (a traits object, a solver, a vector of points).
struct Object {
  template <class T, class D>
  static constexpr bool accepts() { return std::is_convertible<T, D>::value; }
  template <class T, class D>
  static D convert(const T& value, const char*) { return value; }
};

// One tag per parameter. `check` holds the message: a static assertion's text must be a literal.
#define SWEEP_MESHER_3_TAG(tag, Kind, takes)                                                   \
  struct tag##_t : Kind {                                                                      \
    static constexpr const char* name = #tag;                                                  \
    template <class T, class D>                                                                \
    static constexpr void check() {                                                            \
      static_assert(Kind::template accepts<T, D>(),                                            \
                    "Sweep_mesher_3: parameters::" #tag "() takes " takes);                    \
    }                                                                                          \
  };

SWEEP_MESHER_3_TAG(geom_traits, Object, "the traits object of the function's kernel type (a model of SweepTraits_3)")
SWEEP_MESHER_3_TAG(cap_projection, Enumeration<Cap_projection>, "a Sweep_mesher_3::Cap_projection value")
SWEEP_MESHER_3_TAG(edge_nodes, Enumeration<Edge_nodes>, "a Sweep_mesher_3::Edge_nodes value")
SWEEP_MESHER_3_TAG(layer_fit, Enumeration<Layer_fit>, "a Sweep_mesher_3::Layer_fit value")
SWEEP_MESHER_3_TAG(blend_weight, Enumeration<Blend_weight>, "a Sweep_mesher_3::Blend_weight value")
SWEEP_MESHER_3_TAG(method, Enumeration<Sweep_method>, "a Sweep_mesher_3::Sweep_method value")
SWEEP_MESHER_3_TAG(compute_quality, Flag, "a bool")
SWEEP_MESHER_3_TAG(threads, Count, "an integer count (0: every core)")
SWEEP_MESHER_3_TAG(progress, Callback, "a callable as void(const std::string& step, double fraction)")
SWEEP_MESHER_3_TAG(cap_smoothing_threshold, Real, "a number")
SWEEP_MESHER_3_TAG(hex_smoothing_threshold, Real, "a number")
SWEEP_MESHER_3_TAG(newton_tolerance, Real, "a number")
SWEEP_MESHER_3_TAG(newton_max_iterations, Count, "an integer count")
SWEEP_MESHER_3_TAG(sparse_linear_solver, Object,
                   "a model of CGAL's SparseLinearAlgebraWithFactorTraits_d, such as CGAL::Eigen_solver_traits")
SWEEP_MESHER_3_TAG(worst_count, Count, "an integer count")
SWEEP_MESHER_3_TAG(untangle, Flag, "a bool")
SWEEP_MESHER_3_TAG(max_untangle_sweeps, Count, "an integer count")
SWEEP_MESHER_3_TAG(number_of_iterations, Count, "an integer count")
SWEEP_MESHER_3_TAG(size_weight, Real, "a number")
SWEEP_MESHER_3_TAG(quality_guard, Real, "a number")
SWEEP_MESHER_3_TAG(tolerance, Real, "a number")
SWEEP_MESHER_3_TAG(region_quality, Real, "a number")
SWEEP_MESHER_3_TAG(region_rings, Count, "an integer count")
SWEEP_MESHER_3_TAG(use_surface_metric, Flag, "a bool")
SWEEP_MESHER_3_TAG(refinement_passes, Count, "an integer count")
SWEEP_MESHER_3_TAG(max_min_sweeps, Count, "an integer count")
SWEEP_MESHER_3_TAG(target_quality, Real, "a number")
SWEEP_MESHER_3_TAG(reference_uv, Object, "a std::vector of the kernel's Point_2, one per vertex index")
SWEEP_MESHER_3_TAG(element_size, Real, "a number")
SWEEP_MESHER_3_TAG(loop_nodes, Object, "a std::vector<std::size_t>, one node count per loop")
SWEEP_MESHER_3_TAG(path, Object, "a std::vector<Sweep_mesher_3::Path_kernel::Point_3>")
#undef SWEEP_MESHER_3_TAG

} // namespace internal_np

template <class Tag, class T, class Base>
struct Named_parameters;

/// \ingroup PkgSweepMesher3NamedParameters
/// The members that extend a pack, `np.threads(2)`: one for each free function of
/// `Sweep_mesher_3::parameters`, with the same name and meaning, returning the pack with the
/// value prepended. A value is kept with its own type, decayed (a string literal as a pointer);
/// the function that reads it checks the type and the range.
/// \tparam Self the pack that derives from it (CRTP)
template <class Self>
struct Parameter_setters {
#define SWEEP_MESHER_3_SETTER(tag)                                                                  \
  template <class V>                                                                                \
  Named_parameters<internal_np::tag##_t, std::decay_t<const V&>, Self> tag(const V& value) const {  \
    return {value, static_cast<const Self&>(*this)};                                                \
  }
  SWEEP_MESHER_3_SETTER(geom_traits)
  SWEEP_MESHER_3_SETTER(cap_projection)
  SWEEP_MESHER_3_SETTER(edge_nodes)
  SWEEP_MESHER_3_SETTER(layer_fit)
  SWEEP_MESHER_3_SETTER(blend_weight)
  SWEEP_MESHER_3_SETTER(method)
  SWEEP_MESHER_3_SETTER(compute_quality)
  SWEEP_MESHER_3_SETTER(threads)
  SWEEP_MESHER_3_SETTER(progress)
  SWEEP_MESHER_3_SETTER(cap_smoothing_threshold)
  SWEEP_MESHER_3_SETTER(hex_smoothing_threshold)
  SWEEP_MESHER_3_SETTER(newton_tolerance)
  SWEEP_MESHER_3_SETTER(newton_max_iterations)
  SWEEP_MESHER_3_SETTER(sparse_linear_solver)
  SWEEP_MESHER_3_SETTER(worst_count)
  SWEEP_MESHER_3_SETTER(untangle)
  SWEEP_MESHER_3_SETTER(max_untangle_sweeps)
  SWEEP_MESHER_3_SETTER(number_of_iterations)
  SWEEP_MESHER_3_SETTER(size_weight)
  SWEEP_MESHER_3_SETTER(quality_guard)
  SWEEP_MESHER_3_SETTER(tolerance)
  SWEEP_MESHER_3_SETTER(region_quality)
  SWEEP_MESHER_3_SETTER(region_rings)
  SWEEP_MESHER_3_SETTER(use_surface_metric)
  SWEEP_MESHER_3_SETTER(refinement_passes)
  SWEEP_MESHER_3_SETTER(max_min_sweeps)
  SWEEP_MESHER_3_SETTER(target_quality)
  SWEEP_MESHER_3_SETTER(reference_uv)
  SWEEP_MESHER_3_SETTER(element_size)
  SWEEP_MESHER_3_SETTER(loop_nodes)
  SWEEP_MESHER_3_SETTER(path)
#undef SWEEP_MESHER_3_SETTER
};

/// \ingroup PkgSweepMesher3NamedParameters
/// The empty pack: every parameter takes its default. The type of the `np` default argument
/// of every function that takes named parameters.
struct No_parameters : Parameter_setters<No_parameters> {};

/// \ingroup PkgSweepMesher3NamedParameters
/// A pack of named parameters: the value for `Tag`, of the caller's type `T`, before `Base`.
/// Built by the functions of `Sweep_mesher_3::parameters` and the members of
/// `Parameter_setters`, never named by a user. When a tag appears twice, the value given last
/// (the first in the pack) wins.
template <class Tag, class T, class Base>
struct Named_parameters : Parameter_setters<Named_parameters<Tag, T, Base>> {
  /// The pack `b` with `v` for `Tag` before it.
  Named_parameters(const T& v, const Base& b) : value(v), base(b) {}
  T value;  ///< the value given for `Tag`
  Base base;  ///< the rest of the pack
};

/// \ingroup PkgSweepMesher3NamedParameters
/// The free functions that start a pack of named parameters. Each function's reference lists
/// the parameters it reads, with their types and defaults; a parameter it does not read is
/// ignored, as in CGAL. A value of the wrong type stops the compilation with one static
/// assertion that names the parameter ("Sweep_mesher_3: parameters::threads() takes an integer
/// count (0: every core)"); a count out of range or a number that is not finite throws
/// Sweep_error (`Error_code::invalid_argument`) naming the parameter.
namespace parameters {
/// The empty pack: every parameter takes its default.
inline No_parameters default_values() { return {}; }
/// The geometric traits object, a model of `SweepTraits_3` (any CGAL kernel) of the function's
/// `Kernel` type; default `Kernel()`. Read by sweep(), Assembly_3::mesh(), mesh_linking_sides(),
/// quality_report() and smooth_hex_mesh().
template <class V> auto geom_traits(const V& v) { return No_parameters().geom_traits(v); }
/// Step 2: how the target cap's interior nodes are placed, a `Cap_projection`; default
/// `Cap_projection::least_squares_uv`, eq. (14)-(15).
template <class V> auto cap_projection(const V& v) { return No_parameters().cap_projection(v); }
/// Step 3: the nodes of the linking sides' edges along the sweep, an `Edge_nodes`; default
/// `Edge_nodes::follow`, the edge mesher of Section 3.
template <class V> auto edge_nodes(const V& v) { return No_parameters().edge_nodes(v); }
/// Step 4: the levels' least-squares affine fit, a `Layer_fit`; default `Layer_fit::centred`
/// (`Layer_fit::knupp`, eq. (18)-(24), with `Sweep_method::paper`).
template <class V> auto layer_fit(const V& v) { return No_parameters().layer_fit(v); }
/// Step 4: the weight w_k of eq. (26), a `Blend_weight`; default `Blend_weight::level_ratio`, k/r.
template <class V> auto blend_weight(const V& v) { return No_parameters().blend_weight(v); }
/// The published method alone or with the corrections, a `Sweep_method`; default
/// `Sweep_method::corrected`.
template <class V> auto method(const V& v) { return No_parameters().method(v); }
/// Whether sweep() and Assembly_3::mesh() compute the quality report and the boundary test,
/// a `bool`; default `true`.
template <class V> auto compute_quality(const V& v) { return No_parameters().compute_quality(v); }
/// Threads for the inner levels, an integer count; default 0, every core. Exact kernels and
/// small meshes run on one.
template <class V> auto threads(const V& v) { return No_parameters().threads(v); }
/// A callable `void(const std::string& step, double fraction)` told of each step (see
/// `Progress_callback`); default none.
template <class V> auto progress(const V& v) { return No_parameters().progress(v); }
/// Corrected method: the target cap is smoothed in (u,v) when a quad folds or its scaled
/// Jacobian is below this number; default 0.3.
template <class V> auto cap_smoothing_threshold(const V& v) { return No_parameters().cap_smoothing_threshold(v); }
/// Corrected method: the hexes are smoothed, boundary fixed, when one is inverted or its
/// scaled Jacobian is below this number; default 0.2.
template <class V> auto hex_smoothing_threshold(const V& v) { return No_parameters().hex_smoothing_threshold(v); }
/// `Cap_projection::closest_point`: the relative step at which the Gauss-Newton search stops,
/// a number > 0; default 1e-12.
template <class V> auto newton_tolerance(const V& v) { return No_parameters().newton_tolerance(v); }
/// `Cap_projection::closest_point`: the Gauss-Newton search's iteration limit, an integer >= 1;
/// default 50.
template <class V> auto newton_max_iterations(const V& v) { return No_parameters().newton_max_iterations(v); }
/// The sparse solver of the residual correction's harmonic extension, a model of CGAL's
/// `SparseLinearAlgebraWithFactorTraits_d` such as `CGAL::Eigen_solver_traits<...>`; default
/// `Default_sparse_solver`. The caller's type is kept: it chooses the solver.
template <class V> auto sparse_linear_solver(const V& v) { return No_parameters().sparse_linear_solver(v); }
/// quality_report(): how many of the worst hexes the report lists, an integer; default 10.
template <class V> auto worst_count(const V& v) { return No_parameters().worst_count(v); }
/// Smoothing: whether to remove folds first with the regularized energy, a `bool`; default `true`.
template <class V> auto untangle(const V& v) { return No_parameters().untangle(v); }
/// Smoothing: the most sweeps of untangling, an integer; default 300.
template <class V> auto max_untangle_sweeps(const V& v) { return No_parameters().max_untangle_sweeps(v); }
/// Smoothing: the most Gauss-Seidel sweeps of the barrier energy (0: untangle only), an integer;
/// default 30 for hexes, 100 for caps.
template <class V> auto number_of_iterations(const V& v) { return No_parameters().number_of_iterations(v); }
/// Smoothing: the weight of the volume term against the shape term, a number >= 0; larger
/// keeps element sizes closer to the initial ones (a grading). Default 0.1.
template <class V> auto size_weight(const V& v) { return No_parameters().size_weight(v); }
/// Smoothing: a step may lower the worst scaled Jacobian around a node only down to
/// min(its old value, max(quality_guard, the mesh's worst at the start)), a number <= 1;
/// default 0.5.
template <class V> auto quality_guard(const V& v) { return No_parameters().quality_guard(v); }
/// Smoothing: a node rests once it moves less than this times its element size, a number >= 0;
/// default 1e-3.
template <class V> auto tolerance(const V& v) { return No_parameters().tolerance(v); }
/// Smoothing: the scaled Jacobian below which an element's rings of nodes move (above 1: every
/// free node), a number; default 0.5 for hexes, 2 for caps.
template <class V> auto region_quality(const V& v) { return No_parameters().region_quality(v); }
/// Smoothing: how many element rings around the poor (or, untangling, inverted) elements move,
/// an integer; default 2 for hexes, every ring for caps.
template <class V> auto region_rings(const V& v) { return No_parameters().region_rings(v); }
/// Cap smoothing: measure in the surface's first fundamental form, not in (u,v), a `bool`;
/// default `true`.
template <class V> auto use_surface_metric(const V& v) { return No_parameters().use_surface_metric(v); }
/// Cap smoothing: passes against the present sizes once nothing folds, while the worst quad is
/// below `target_quality`, an integer; default 3.
template <class V> auto refinement_passes(const V& v) { return No_parameters().refinement_passes(v); }
/// Cap smoothing: sweeps of the pattern search that raises the worst quad, an integer;
/// default 20.
template <class V> auto max_min_sweeps(const V& v) { return No_parameters().max_min_sweeps(v); }
/// Cap smoothing: the worst quad's scaled Jacobian the refinement aims at, a number; default 0.3.
template <class V> auto target_quality(const V& v) { return No_parameters().target_quality(v); }
/// Cap smoothing: per vertex index, the (u,v) of a valid mesh with the same quads whose shapes
/// are the references, a `std::vector<Kernel::Point_2>`; default none (the initial sizes).
template <class V> auto reference_uv(const V& v) { return No_parameters().reference_uv(v); }
/// make_cap_to_cap_volume(): the boundary node spacing, a number > 0 (the user's length unit);
/// needed unless `loop_nodes` is given.
template <class V> auto element_size(const V& v) { return No_parameters().element_size(v); }
/// make_cap_to_cap_volume(): the node count of each loop, even and at least 4, a
/// `std::vector<std::size_t>`; default: from `element_size`.
template <class V> auto loop_nodes(const V& v) { return No_parameters().loop_nodes(v); }
/// make_cap_to_cap_volume(): a polyline from cap to cap, interpolated by a natural cubic spline,
/// a `std::vector<Path_kernel::Point_3>`; default: the segment between the outer loops' centroids.
template <class V> auto path(const V& v) { return No_parameters().path(v); }
} // namespace parameters

namespace internal {

/// The value given for `Tag` in `np`, checked and converted to the type of `default_value`,
/// or `default_value` when `np` has none.
template <class Tag, class D>
D get_parameter(const No_parameters&, const D& default_value) { return default_value; }

template <class Tag, class D, class T, class Tag2, class Base>
D get_parameter(const Named_parameters<Tag2, T, Base>& np, const D& default_value) {
  if constexpr (std::is_same<Tag, Tag2>::value) {
    Tag::template check<T, D>();
    if constexpr (Tag::template accepts<T, D>()) return Tag::template convert<T, D>(np.value, Tag::name);
    else return default_value;  // the static assertion has said why
  } else {
    return get_parameter<Tag>(np.base, default_value);
  }
}

/// Whether `np` gives a value for `Tag`.
template <class Tag, class NP>
struct Has_parameter : std::false_type {};
template <class Tag, class T, class Tag2, class Base>
struct Has_parameter<Tag, Named_parameters<Tag2, T, Base>>
  : std::integral_constant<bool, std::is_same<Tag, Tag2>::value || Has_parameter<Tag, Base>::value> {};

/// The caller's type for `Tag` in `NP`, or `Default`: for parameters whose type is a choice
/// (the sparse solver).
template <class Tag, class NP, class Default>
struct Parameter_type { using type = Default; };
template <class Tag, class T, class Tag2, class Base, class Default>
struct Parameter_type<Tag, Named_parameters<Tag2, T, Base>, Default> {
  using type = std::conditional_t<std::is_same<Tag, Tag2>::value, T,
                                  typename Parameter_type<Tag, Base, Default>::type>;
};

} // namespace internal
} // namespace Sweep_mesher_3

#endif
