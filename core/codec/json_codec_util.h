#pragma once

// Decoding helpers of the JSON codec (core/session internal): strict getters that throw a
// CodecError naming the field path.

#include "core/common/result.h"

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdint>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace drillcal::codec::detail {

// A decoding failure with the path of the bad field.
struct CodecError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// The path format of every decoding error: "'key' > inner" / "'key': message", "[i]: message".
[[noreturn]] void RethrowUnder(const std::string& key, const CodecError& e);
[[noreturn]] void RethrowAt(std::size_t index, const CodecError& e);

// Decoders for value types without ADL hooks.
void Decode(const nlohmann::json& j, double& out);
void Decode(const nlohmann::json& j, int& out);
void Decode(const nlohmann::json& j, std::int64_t& out);  // ids
void Decode(const nlohmann::json& j, bool& out);
void Decode(const nlohmann::json& j, std::string& out);
void Decode(const nlohmann::json& j, Eigen::Vector2d& out);
void Decode(const nlohmann::json& j, Eigen::Vector3d& out);
void Decode(const nlohmann::json& j, std::map<std::string, Eigen::Vector2d>& out);

// Types with a from_json overload (drillcal structs and enums).
template <typename T>
auto Decode(const nlohmann::json& j, T& out) -> decltype(from_json(j, out), void()) {
  from_json(j, out);
}

template <typename T>
void Decode(const nlohmann::json& j, std::vector<T>& out) {
  if (!j.is_array()) throw CodecError("expected a list");
  out.clear();
  out.reserve(j.size());
  for (std::size_t i = 0; i < j.size(); ++i) {
    T item{};
    try {
      Decode(j[i], item);
    } catch (const CodecError& e) {
      RethrowAt(i, e);
    }
    out.push_back(std::move(item));
  }
}

inline void RequireObject(const nlohmann::json& j) {
  if (!j.is_object()) throw CodecError("expected a JSON object");
}

// Required field.
template <typename T>
void Get(const nlohmann::json& j, const char* key, T& out) {
  RequireObject(j);
  auto it = j.find(key);
  if (it == j.end()) throw CodecError(std::string("'") + key + "' is missing");
  try {
    Decode(*it, out);
  } catch (const CodecError& e) {
    RethrowUnder(key, e);
  }
}

// Optional field: keeps `out` when absent.
template <typename T>
void GetOr(const nlohmann::json& j, const char* key, T& out) {
  RequireObject(j);
  if (j.contains(key) && !j.at(key).is_null()) Get(j, key, out);
}

// std::optional field: nullopt when absent or null.
template <typename T>
void GetOptional(const nlohmann::json& j, const char* key, std::optional<T>& out) {
  RequireObject(j);
  out.reset();
  if (j.contains(key) && !j.at(key).is_null()) {
    T v{};
    Get(j, key, v);
    out = std::move(v);
  }
}

// Decodes with the helpers above; kParse error naming the field.
template <typename T>
Result<T> FromJsonVia(const nlohmann::json& j) {
  try {
    T out{};
    Decode(j, out);
    return out;
  } catch (const std::exception& e) {
    return MakeError(ErrorCode::kParse, e.what());
  }
}

nlohmann::json Vec(const Eigen::Vector2d& v);
nlohmann::json Vec(const Eigen::Vector3d& v);
nlohmann::json VecList(const std::vector<Eigen::Vector3d>& v);
nlohmann::json PointMap(const std::map<std::string, Eigen::Vector2d>& m);

}  // namespace drillcal::codec::detail
