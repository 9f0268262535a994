#pragma once

// The one JSON layer: each struct's JSON form is ONE field table (key, member, required or
// optional), from which both directions are made; enums are one name table. Reading is strict
// about types (a wrong type or a missing required field is an error naming its path, e.g.
// "'residuals' > [0]: 'd_mm' > [1]: expected a number") and, for files people write (cell
// configurations, scenarios), about keys: an unknown key is an error too, so a typo is never
// silently a default. Session payloads are read leniently about keys (a newer drillcal may add a
// field), never about types.
//
// A table is declared next to the codec of its type (json_codec_*.cpp):
//   template <> struct FieldsOf<XyzAbc> {
//     static constexpr auto fields = std::make_tuple(Required("x", &XyzAbc::x), ...);
//   };
// and its to_json/from_json overloads are then one line each (DRILLCAL_JSON_FIELDS_CODEC).

#include "core/codec/json_codec_util.h"
#include "core/geometry/pose.h"

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include <array>
#include <map>
#include <optional>
#include <string>
#include <tuple>
#include <type_traits>
#include <utility>
#include <vector>

namespace drillcal::codec {

// What a reader does with keys no field names.
enum class UnknownKeys { kIgnore, kReject };

enum class Presence { kRequired, kOptional };  // optional: absent or null keeps the default

template <class T, class M>
struct Field {
  const char* key;
  M T::*member;
  Presence presence;
};
template <class T, class M>
constexpr Field<T, M> Required(const char* key, M T::*member) {
  return {key, member, Presence::kRequired};
}
template <class T, class M>
constexpr Field<T, M> Optional(const char* key, M T::*member) {
  return {key, member, Presence::kOptional};
}

// A field whose JSON form is not its type's (a pose as [x, y, z, a, b, c] in a scenario, a whole
// number written as 2448.0): `C` has `static nlohmann::json Write(const M&)` and
// `static void Read(const nlohmann::json&, M&)` (throwing CodecError).
template <class T, class M, class C>
struct FieldWith {
  using Codec = C;
  const char* key;
  M T::*member;
  Presence presence;
};
template <class C, class T, class M>
constexpr FieldWith<T, M, C> OptionalWith(const char* key, M T::*member) {
  return {key, member, Presence::kOptional};
}
template <class C, class T, class M>
constexpr FieldWith<T, M, C> RequiredWith(const char* key, M T::*member) {
  return {key, member, Presence::kRequired};
}
template <class F>
concept HasCodec = requires {
  typename F::Codec;
};

// Specialised per struct (fields) and per enum (names: std::array of {value, "name"}, and what
// the enum is, for messages: "unknown robust loss 'l2' (none, huber, cauchy)").
template <class T>
struct FieldsOf;
template <class E>
struct NamesOf;

template <class T>
concept HasFields = requires {
  FieldsOf<T>::fields;
};
template <class E>
concept HasNames = requires {
  NamesOf<E>::names;
};

namespace detail {

// The reading mode of the current decode (thread-local: from_json has no extra parameter).
UnknownKeys& CurrentUnknownKeys();
struct UnknownKeysScope {
  explicit UnknownKeysScope(UnknownKeys mode) : saved_(CurrentUnknownKeys()) {
    CurrentUnknownKeys() = mode;
  }
  ~UnknownKeysScope() { CurrentUnknownKeys() = saved_; }
  UnknownKeysScope(const UnknownKeysScope&) = delete;
  UnknownKeysScope& operator=(const UnknownKeysScope&) = delete;

 private:
  UnknownKeys saved_;
};

template <class T>
struct IsOptional : std::false_type {};
template <class T>
struct IsOptional<std::optional<T>> : std::true_type {};

// ---- writing ----
template <class M>
nlohmann::json Write(const M& v);

nlohmann::json WriteValue(const Rigid3& v);                       // json_fields.cpp
nlohmann::json WriteValue(const Eigen::Matrix<double, 6, 6>& v);  // rows
nlohmann::json WriteValue(const Eigen::MatrixXd& v);              // rows
inline nlohmann::json WriteValue(const Eigen::Vector2d& v) { return Vec(v); }
inline nlohmann::json WriteValue(const Eigen::Vector3d& v) { return Vec(v); }

template <class M>
nlohmann::json Write(const M& v) {
  if constexpr (HasFields<M>) {
    nlohmann::json j = nlohmann::json::object();
    std::apply(
        [&](const auto&... f) {
          (
              [&] {
                const auto& m = v.*(f.member);
                using MT = std::remove_cvref_t<decltype(m)>;
                if constexpr (HasCodec<std::remove_cvref_t<decltype(f)>>) {
                  j[f.key] = std::remove_cvref_t<decltype(f)>::Codec::Write(m);
                } else if constexpr (IsOptional<MT>::value) {
                  if (m) j[f.key] = Write(*m);
                } else {
                  j[f.key] = Write(m);
                }
              }(),
              ...);
        },
        FieldsOf<M>::fields);
    return j;
  } else if constexpr (HasNames<M>) {
    for (const auto& [value, name] : NamesOf<M>::names) {
      if (value == v) return name;
    }
    return nullptr;
  } else if constexpr (std::is_same_v<M, Rigid3> || std::is_same_v<M, Eigen::Vector2d> ||
                       std::is_same_v<M, Eigen::Vector3d> ||
                       std::is_same_v<M, Eigen::Matrix<double, 6, 6>> ||
                       std::is_same_v<M, Eigen::MatrixXd>) {
    return WriteValue(v);
  } else if constexpr (requires {
                         v.begin();
                         v.end();
                         typename M::value_type;
                       } &&
                       !std::is_same_v<M, std::string>) {
    using V = typename M::value_type;
    if constexpr (requires { typename M::mapped_type; }) {
      nlohmann::json j = nlohmann::json::object();
      for (const auto& [k, x] : v) j[k] = Write(x);
      return j;
    } else {
      nlohmann::json j = nlohmann::json::array();
      for (const V& x : v) j.push_back(Write(x));
      return j;
    }
  } else if constexpr (std::is_arithmetic_v<M> || std::is_same_v<M, std::string>) {
    return v;
  } else {
    nlohmann::json j;
    to_json(j, v);  // a type with its own codec (ADL)
    return j;
  }
}

// ---- reading ----
template <class M>
void Read(const nlohmann::json& j, M& out);

void ReadValue(const nlohmann::json& j, Rigid3& out);                       // json_fields.cpp
void ReadValue(const nlohmann::json& j, Eigen::Matrix<double, 6, 6>& out);  // 6 rows of 6
void ReadValue(const nlohmann::json& j, Eigen::MatrixXd& out);              // rows of equal length

template <class M>
void Read(const nlohmann::json& j, M& out) {
  if constexpr (HasFields<M>) {
    RequireObject(j);
    if (CurrentUnknownKeys() == UnknownKeys::kReject) {
      for (auto it = j.begin(); it != j.end(); ++it) {
        bool known = false;
        std::apply([&](const auto&... f) { ((known = known || it.key() == f.key), ...); },
                   FieldsOf<M>::fields);
        if (!known) {
          std::string names;
          std::apply(
              [&](const auto&... f) {
                ((names += (names.empty() ? "" : ", ") + std::string(f.key)), ...);
              },
              FieldsOf<M>::fields);
          throw CodecError("unknown key '" + it.key() + "' (known: " + names + ")");
        }
      }
    }
    std::apply(
        [&](const auto&... f) {
          (
              [&] {
                auto& m = out.*(f.member);
                using MT = std::remove_cvref_t<decltype(m)>;
                auto it = j.find(f.key);
                // Absent, or null in an optional field: the default (std::optional: nullopt).
                // Null in a required field is read (and refused with the reason).
                if constexpr (HasCodec<std::remove_cvref_t<decltype(f)>>) {
                  if (it == j.end() || (f.presence == Presence::kOptional && it->is_null())) {
                    if (f.presence == Presence::kRequired)
                      throw CodecError(std::string("'") + f.key + "' is missing");
                    return;
                  }
                  try {
                    std::remove_cvref_t<decltype(f)>::Codec::Read(*it, m);
                  } catch (const CodecError& e) {
                    RethrowUnder(f.key, e);
                  }
                } else if constexpr (IsOptional<MT>::value) {
                  m.reset();
                  if (it == j.end() || it->is_null()) return;
                  typename MT::value_type v{};
                  try {
                    Read(*it, v);
                  } catch (const CodecError& e) {
                    RethrowUnder(f.key, e);
                  }
                  m = std::move(v);
                } else {
                  if (it == j.end() || (f.presence == Presence::kOptional && it->is_null())) {
                    if (f.presence == Presence::kRequired)
                      throw CodecError(std::string("'") + f.key + "' is missing");
                    return;
                  }
                  try {
                    Read(*it, m);
                  } catch (const CodecError& e) {
                    RethrowUnder(f.key, e);
                  }
                }
              }(),
              ...);
        },
        FieldsOf<M>::fields);
  } else if constexpr (HasNames<M>) {
    if (!j.is_string()) throw CodecError(std::string("expected a name, got ") + j.type_name());
    const std::string s = j.get<std::string>();
    std::string names;
    for (const auto& [value, name] : NamesOf<M>::names) {
      if (s == name) {
        out = value;
        return;
      }
      names += (names.empty() ? "" : ", ") + std::string(name);
    }
    throw CodecError("unknown " + std::string(NamesOf<M>::what) + " '" + s + "' (" + names + ")");
  } else if constexpr (std::is_same_v<M, Rigid3> ||
                       std::is_same_v<M, Eigen::Matrix<double, 6, 6>> ||
                       std::is_same_v<M, Eigen::MatrixXd>) {
    ReadValue(j, out);
  } else if constexpr (std::is_same_v<M, double> || std::is_same_v<M, int> ||
                       std::is_same_v<M, std::int64_t> || std::is_same_v<M, bool> ||
                       std::is_same_v<M, std::string> || std::is_same_v<M, Eigen::Vector2d> ||
                       std::is_same_v<M, Eigen::Vector3d>) {
    Decode(j, out);
  } else if constexpr (requires { typename M::mapped_type; }) {
    RequireObject(j);
    out.clear();
    for (auto it = j.begin(); it != j.end(); ++it) {
      try {
        Read(*it, out[it.key()]);
      } catch (const CodecError& e) {
        RethrowUnder(it.key(), e);
      }
    }
  } else if constexpr (requires {
                         typename M::value_type;
                         out.push_back(typename M::value_type{});
                       }) {
    if (!j.is_array()) throw CodecError("expected a list");
    out.clear();
    out.reserve(j.size());
    for (std::size_t i = 0; i < j.size(); ++i) {
      typename M::value_type item{};
      try {
        Read(j[i], item);
      } catch (const CodecError& e) {
        RethrowAt(i, e);
      }
      out.push_back(std::move(item));
    }
  } else {
    from_json(j, out);  // a type with its own codec (ADL)
  }
}

}  // namespace detail
}  // namespace drillcal::codec

// The to_json/from_json pair of a type with a field or name table (declare in the type's
// namespace, define in a .cpp after the table).
#define DRILLCAL_JSON_FIELDS_CODEC(Type)                                                      \
  void to_json(nlohmann::json& j, const Type& v) { j = ::drillcal::codec::detail::Write(v); } \
  void from_json(const nlohmann::json& j, Type& v) { ::drillcal::codec::detail::Read(j, v); }
