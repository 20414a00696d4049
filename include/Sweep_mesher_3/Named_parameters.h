// SPDX-License-Identifier: GPL-3.0-or-later
// CGAL-style named parameters for the package's functions: a free function per option in
// Sweep_mesher_3::parameters that starts a pack, and the same names as members that extend
// it, e.g. parameters::layers(20).edge_nodes(Edge_nodes::equidistant). CGAL's own list
// cannot be extended, hence this small one.
#ifndef SWEEP_MESHER_3_NAMED_PARAMETERS_H
#define SWEEP_MESHER_3_NAMED_PARAMETERS_H

#include <type_traits>
#include <utility>

// Every option of the package: add a name here and it exists in both forms.
#define SWEEP_MESHER_3_PARAMETER_LIST(X) \
  X(cap_projection)                      \
  X(edge_nodes)                          \
  X(layer_fit)                           \
  X(blend_weight)                        \
  X(compute_quality)                     \
  X(newton_tolerance)                    \
  X(newton_max_iterations)               \
  X(threads)                             \
  X(progress)                            \
  X(method)                              \
  X(cap_smoothing_threshold)             \
  X(hex_smoothing_threshold)

namespace Sweep_mesher_3 {
namespace internal_np {
#define SWEEP_MESHER_3_TAG(name) struct name##_t {};
SWEEP_MESHER_3_PARAMETER_LIST(SWEEP_MESHER_3_TAG)
#undef SWEEP_MESHER_3_TAG
} // namespace internal_np

template <class Tag, class T, class Base>
struct Named_parameters;

template <class Self>
struct Parameter_setters {
#define SWEEP_MESHER_3_SETTER(name)                                                   \
  template <class V>                                                                  \
  Named_parameters<internal_np::name##_t, V, Self> name(const V& value) const {       \
    return Named_parameters<internal_np::name##_t, V, Self>(value, static_cast<const Self&>(*this)); \
  }
  SWEEP_MESHER_3_PARAMETER_LIST(SWEEP_MESHER_3_SETTER)
#undef SWEEP_MESHER_3_SETTER
};

struct No_parameters : Parameter_setters<No_parameters> {};

template <class Tag, class T, class Base>
struct Named_parameters : Parameter_setters<Named_parameters<Tag, T, Base>> {
  Named_parameters(const T& v, const Base& b) : value(v), base(b) {}
  T value;
  Base base;
};

namespace parameters {
inline No_parameters default_values() { return {}; }
#define SWEEP_MESHER_3_FREE(name) \
  template <class V>              \
  auto name(const V& value) { return No_parameters().name(value); }
SWEEP_MESHER_3_PARAMETER_LIST(SWEEP_MESHER_3_FREE)
#undef SWEEP_MESHER_3_FREE
} // namespace parameters

namespace internal {

// The value given for Tag in the pack, converted to the default's type, or the default.
template <class Tag, class D>
D get_parameter(const No_parameters&, const D& default_value) { return default_value; }

template <class Tag, class D, class T, class Tag2, class Base>
D get_parameter(const Named_parameters<Tag2, T, Base>& np, const D& default_value) {
  if constexpr (std::is_same<Tag, Tag2>::value) return static_cast<D>(np.value);
  else return get_parameter<Tag>(np.base, default_value);
}

} // namespace internal
} // namespace Sweep_mesher_3

#endif
