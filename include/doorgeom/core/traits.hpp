// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \file
/// The customization point that adapts a user's own 3-D point type.
///
/// Specialize `doorgeom::point_traits<T>` with `using scalar = ...;` and static `x(p)`, `y(p)`,
/// `z(p)`, or write one line at global scope:
/// \code
/// struct my_point { float x, y, z; std::uint8_t intensity; };
/// DOORGEOM_REGISTER_POINT_3D(my_point, float, x, y, z)
/// auto view = doorgeom::make_cloud_view(my_points);   // zero-copy: x, y, z are consecutive floats
/// \endcode
/// Registered types whose x, y, z are consecutive floats are viewed without a copy
/// (`make_cloud_view`); any adapted type can be copied with `to_points`. An unadapted or
/// incompletely adapted type fails to compile with a message that says what is missing.

#include <cstddef>
#include <type_traits>
#include <utility>

namespace doorgeom {

/// Primary template: deliberately unusable.
template <class T, class Enable = void>
struct point_traits {
  static_assert(sizeof(T) == 0,
                "doorgeom: specialize doorgeom::point_traits<T> or use "
                "DOORGEOM_REGISTER_POINT_3D(T, float, x, y, z)");
};

namespace detail {
template <class T, class = void>
struct has_point_accessors : std::false_type {};
template <class T>
struct has_point_accessors<T, std::void_t<typename point_traits<T>::scalar,
                                          decltype(point_traits<T>::x(std::declval<const T&>())),
                                          decltype(point_traits<T>::y(std::declval<const T&>())),
                                          decltype(point_traits<T>::z(std::declval<const T&>()))>>
    : std::true_type {};

template <class T, class = void>
struct has_point_layout : std::false_type {};
template <class T>
struct has_point_layout<
    T, std::void_t<decltype(point_traits<T>::offset_x), decltype(point_traits<T>::offset_y),
                   decltype(point_traits<T>::offset_z)>>
    : std::bool_constant<std::is_same<typename point_traits<T>::scalar, float>::value &&
                         point_traits<T>::offset_y == point_traits<T>::offset_x + sizeof(float) &&
                         point_traits<T>::offset_z ==
                             point_traits<T>::offset_x + 2 * sizeof(float)> {};
}  // namespace detail

/// True when point_traits<T> provides scalar, x(p), y(p) and z(p).
template <class T>
constexpr bool is_point_adapted_v = detail::has_point_accessors<T>::value;

/// True when T can be viewed without a copy: float x, y, z stored consecutively.
template <class T>
constexpr bool is_point_layout_compatible_v = detail::has_point_layout<T>::value;

}  // namespace doorgeom

/// Adapt a point struct with members X, Y, Z of scalar type S. Use at global namespace scope.
#define DOORGEOM_REGISTER_POINT_3D(T, S, X, Y, Z)           \
  namespace doorgeom {                                      \
  template <>                                               \
  struct point_traits<T> {                                  \
    using scalar = S;                                       \
    static S x(const T& p) noexcept { return p.X; }         \
    static S y(const T& p) noexcept { return p.Y; }         \
    static S z(const T& p) noexcept { return p.Z; }         \
    static constexpr std::size_t offset_x = offsetof(T, X); \
    static constexpr std::size_t offset_y = offsetof(T, Y); \
    static constexpr std::size_t offset_z = offsetof(T, Z); \
  };                                                        \
  }
