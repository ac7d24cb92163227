// A small JSON document builder for run reports (report.json, info.json,
// metrics.json): ordered objects, arrays, numbers, strings, booleans, null.
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace slamnav::common {

class Json {
 public:
  Json() = default;  ///< null
  Json(bool b);
  Json(int v);
  Json(unsigned v);
  Json(long v);
  Json(unsigned long v);
  Json(long long v);
  Json(unsigned long long v);
  Json(double v);  ///< non-finite values are written as null
  Json(const char* s);
  Json(std::string s);

  static Json object();
  static Json array();

  /// Object member (created on first use, insertion order kept).
  Json& operator[](const std::string& key);
  /// Append to an array.
  Json& push(Json v);

  std::string dump(int indent = 2) const;

 private:
  enum class Type { Null, Bool, Number, Integer, String, Array, Object };
  void write(std::string& out, int indent, int depth) const;

  Type type_ = Type::Null;
  bool b_ = false;
  double num_ = 0;
  long long int_ = 0;
  std::string str_;
  std::vector<Json> items_;
  std::vector<std::pair<std::string, Json>> members_;
};

}  // namespace slamnav::common
