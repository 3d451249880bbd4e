// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Parameter files of the detect and eval commands: one table per detector maps every field of
// its params struct to a flat dotted key ("lsd.quant", "measures.door_width"), so that the same
// table reads a `--params FILE` and writes `--dump-params`; what one writes the other reads
// back unchanged. The file is a JSON object
//   {"schema": "doorgeom.<detector>_params.v1", "preset": "improved", "<key>": value, ...}
// "schema" is optional on input (when present it must match), "preset" ("paper" or "improved")
// is applied first, then every other key overrides one field. Values: numbers (a float field
// takes any number within float range, an integer field a whole number within its range), true /
// false, null for NaN (a value the params define as "unknown"), [x, y, z] for vectors,
// {"ideals": [...], "deviation": d} for a Gaussian measure, and a name for an enumeration
// ("delta": "complement" or "printed", "colour.metric": "rgb" or "ciede2000", "lines.key":
// "intercept" or "level"). An unknown key or a wrong type is a usage error naming the file and
// the key.

#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <type_traits>
#include <variant>
#include <vector>

#include <Eigen/Core>

#include <doorgeom/detect/hallway_doorway/params.hpp>
#include <doorgeom/detect/line_door/params.hpp>
#include <doorgeom/rating/gaussian_rating.hpp>

#include "cli.hpp"
#include "json.hpp"

namespace doorgeom::tool {

namespace detail {
struct no_type {};
/// std::uint64_t when it is another type than std::size_t (a seed), else a placeholder.
using u64_target =
    std::conditional_t<std::is_same_v<std::size_t, std::uint64_t>, no_type, std::uint64_t>;
}  // namespace detail

using param_target =
    std::variant<double*, float*, int*, std::size_t*, detail::u64_target*, bool*, Eigen::Vector3f*,
                 gaussian_measure<double>*, delta_formula*, colour_metric*, merge_key*>;

struct param_field {
  const char* key;
  param_target target;
};

namespace detail {

/// The names of an enumeration's values, as parameter files spell them.
struct enum_name {
  int value;
  const char* name;
};
inline std::vector<enum_name> enum_names(const colour_metric*) {
  return {{static_cast<int>(colour_metric::rgb), "rgb"},
          {static_cast<int>(colour_metric::ciede2000), "ciede2000"}};
}
inline std::vector<enum_name> enum_names(const merge_key*) {
  return {{static_cast<int>(merge_key::intercept), "intercept"},
          {static_cast<int>(merge_key::level), "level"}};
}

template <class E>
json enum_value(const E* p) {
  for (const auto& n : enum_names(p))
    if (n.value == static_cast<int>(*p)) return n.name;
  return static_cast<int>(*p);  // not a named value (validate() refuses it)
}

template <class E>
void set_enum(E* p, const json& v, const std::string& where) {
  std::string rule;
  for (const auto& n : enum_names(p)) {
    if (v.is_string() && v == n.name) {
      *p = static_cast<E>(n.value);
      return;
    }
    rule += std::string(rule.empty() ? "" : " or ") + "\"" + n.name + "\"";
  }
  throw json_error(where + " must be " + rule);
}

/// A field's value with the fewest significant digits that read back as the same bits: 0.02f
/// is written 0.02, not 0.0199999996 (floats need at most 9 digits, doubles 17).
inline json param_number(double v, bool is_float) {
  if (std::isnan(v)) return nullptr;
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  for (int digits = 1; digits < 17; ++digits) {
    const json j = out_number(v, digits);
    const double back = j.get<double>();
    if (is_float ? static_cast<float>(back) == static_cast<float>(v) : back == v) return j;
  }
  return out_number(v, 17);
}

inline double read_real(const json& v, const std::string& where) {
  if (v.is_null()) return std::numeric_limits<double>::quiet_NaN();
  if (v.is_string() && (v == "inf" || v == "-inf"))
    return v == "inf" ? std::numeric_limits<double>::infinity()
                      : -std::numeric_limits<double>::infinity();
  return to_number(v, where);
}

inline std::uint64_t read_unsigned(const json& v, const std::string& where, std::uint64_t hi) {
  const std::string rule = where + " must be an integer in [0, " + std::to_string(hi) + "]";
  if (v.is_number_unsigned()) {
    const auto u = v.get<std::uint64_t>();
    if (u > hi) throw json_error(rule);
    return u;
  }
  if (v.is_number_integer()) {
    const auto i = v.get<std::int64_t>();
    if (i < 0 || static_cast<std::uint64_t>(i) > hi) throw json_error(rule);
    return static_cast<std::uint64_t>(i);
  }
  if (v.is_number_float()) {  // 2.0 is 2; 2.5, 1e300 are errors
    const double d = v.get<double>();
    if (!(d >= 0 && d <= 9007199254740992.0) || d != std::floor(d) ||
        static_cast<std::uint64_t>(d) > hi)
      throw json_error(rule);
    return static_cast<std::uint64_t>(d);
  }
  throw json_error(rule);
}

}  // namespace detail

/// The value of one field as JSON.
inline json param_value(const param_target& target) {
  return std::visit(
      [](auto* p) -> json {
        using T = std::remove_pointer_t<decltype(p)>;
        if constexpr (std::is_same_v<T, double>) {
          return detail::param_number(*p, false);
        } else if constexpr (std::is_same_v<T, float>) {
          return detail::param_number(*p, true);
        } else if constexpr (std::is_same_v<T, detail::no_type>) {
          return nullptr;
        } else if constexpr (std::is_same_v<T, Eigen::Vector3f>) {
          return json::array({detail::param_number(p->x(), true),
                              detail::param_number(p->y(), true),
                              detail::param_number(p->z(), true)});
        } else if constexpr (std::is_same_v<T, delta_formula>) {
          return *p == delta_formula::printed ? "printed" : "complement";
        } else if constexpr (std::is_enum_v<T>) {
          return detail::enum_value(p);
        } else if constexpr (std::is_same_v<T, gaussian_measure<double>>) {
          json ideals = json::array();
          for (std::size_t k = 0; k < p->ideal_count && k < p->ideals.size(); ++k)
            ideals.push_back(detail::param_number(p->ideals[k], false));
          return {{"ideals", ideals}, {"deviation", detail::param_number(p->deviation, false)}};
        } else {  // bool, int, std::size_t, std::uint64_t
          return *p;
        }
      },
      target);
}

namespace detail {
inline void set_float(float* p, const json& v, const std::string& where) {
  const double d = read_real(v, where);
  const double lim = static_cast<double>(std::numeric_limits<float>::max());
  if (std::isfinite(d) && !(d >= -lim && d <= lim))
    throw json_error(where + " must be within the float range");
  *p = static_cast<float>(d);
}

inline void set_measure(gaussian_measure<double>* p, const json& v, const std::string& where) {
  if (!v.is_object()) throw json_error(where + " must be {\"ideals\": [...], \"deviation\": d}");
  for (const auto& item : v.items())
    if (item.key() != "ideals" && item.key() != "deviation")
      throw json_error(where + ": unknown key " + item.key() + " (ideals, deviation)");
  if (const auto d = v.find("deviation"); d != v.end())
    p->deviation = read_real(*d, where + ".deviation");
  if (const auto i = v.find("ideals"); i != v.end()) {
    if (!i->is_array() || i->empty() || i->size() > p->ideals.size())
      throw json_error(where + ".ideals must be an array of 1 to " +
                       std::to_string(p->ideals.size()) + " numbers");
    p->ideal_count = i->size();
    for (std::size_t k = 0; k < i->size(); ++k)
      p->ideals[k] = to_number((*i)[k], where + ".ideals[" + std::to_string(k) + "]");
  }
}
}  // namespace detail

/// Sets one field from `v`; throws json_error naming `where` (file: key) for a wrong type.
inline void set_param(const param_target& target, const json& v, const std::string& where) {
  std::visit(
      [&](auto* p) {
        using T = std::remove_pointer_t<decltype(p)>;
        if constexpr (std::is_same_v<T, double>) {
          *p = detail::read_real(v, where);
        } else if constexpr (std::is_same_v<T, float>) {
          detail::set_float(p, v, where);
        } else if constexpr (std::is_same_v<T, int>) {
          *p = to_int(v, where);
        } else if constexpr (std::is_same_v<T, bool>) {
          if (!v.is_boolean()) throw json_error(where + " must be true or false");
          *p = v.get<bool>();
        } else if constexpr (std::is_same_v<T, Eigen::Vector3f>) {
          if (!v.is_array() || v.size() != 3) throw json_error(where + " must be [x, y, z]");
          for (int k = 0; k < 3; ++k)
            detail::set_float(&(*p)[k], v[static_cast<std::size_t>(k)],
                              where + "[" + std::to_string(k) + "]");
        } else if constexpr (std::is_same_v<T, gaussian_measure<double>>) {
          detail::set_measure(p, v, where);
        } else if constexpr (std::is_same_v<T, delta_formula>) {
          if (v == "complement") {
            *p = delta_formula::complement;
          } else if (v == "printed") {
            *p = delta_formula::printed;
          } else {
            throw json_error(where + " must be \"complement\" or \"printed\"");
          }
        } else if constexpr (std::is_enum_v<T>) {
          detail::set_enum(p, v, where);
        } else if constexpr (std::is_same_v<T, detail::no_type>) {
        } else {  // std::size_t, std::uint64_t
          *p = static_cast<T>(detail::read_unsigned(v, where, std::numeric_limits<T>::max()));
        }
      },
      target);
}

/// The parameter file as JSON: schema, preset, then every field of the table in its order.
inline json dump_params(const std::string& schema, const std::string& preset,
                        const std::vector<param_field>& fields) {
  json doc;
  doc["schema"] = schema;
  doc["preset"] = preset;
  for (const auto& f : fields) doc[f.key] = param_value(f.target);
  return doc;
}

/// Checks a document's "schema" when it has one: a different id is a usage error naming the
/// file (files without one are read as the expected kind).
inline void check_schema(const json& doc, const std::string& expected, const std::string& path) {
  if (!doc.is_object()) return;
  const auto s = doc.find("schema");
  if (s == doc.end()) return;
  if (!s->is_string() || *s != expected)
    throw usage_error{path + ": schema " + (s->is_string() ? s->get<std::string>() : s->dump()) +
                      ", expected " + expected};
}

/// The "preset" of a parameter file ("" when it has none); a value other than paper or improved
/// is a usage error naming the file.
inline std::string file_preset(const json& doc, const std::string& path) {
  const auto p = doc.find("preset");
  if (p == doc.end()) return "";
  if (!p->is_string() || (*p != "paper" && *p != "improved"))
    throw usage_error{path + ": preset must be \"paper\" or \"improved\""};
  return p->get<std::string>();
}

/// Applies every key of `doc` but "schema" and "preset" to the fields of the table.
inline void apply_params(const json& doc, const std::vector<param_field>& fields,
                         const std::string& path) {
  for (const auto& [key, value] : doc.items()) {
    if (key == "schema" || key == "preset") continue;
    const param_field* field = nullptr;
    for (const auto& f : fields)
      if (key == f.key) field = &f;
    if (!field) throw usage_error{path + ": unknown parameter " + key};
    set_param(field->target, value, path + ": " + key);
  }
}

}  // namespace doorgeom::tool
