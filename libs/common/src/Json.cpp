#include "slamnav/common/Json.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace slamnav::common {

Json::Json(bool b) : type_(Type::Bool), b_(b) {}
Json::Json(int v) : type_(Type::Integer), int_(v) {}
Json::Json(unsigned v) : type_(Type::Integer), int_(v) {}
Json::Json(long v) : type_(Type::Integer), int_(v) {}
Json::Json(unsigned long v) : type_(Type::Integer), int_(static_cast<long long>(v)) {}
Json::Json(long long v) : type_(Type::Integer), int_(v) {}
Json::Json(unsigned long long v) : type_(Type::Integer), int_(static_cast<long long>(v)) {}
Json::Json(double v) : type_(std::isfinite(v) ? Type::Number : Type::Null), num_(v) {}
Json::Json(const char* s) : type_(Type::String), str_(s) {}
Json::Json(std::string s) : type_(Type::String), str_(std::move(s)) {}

Json Json::object() {
  Json j;
  j.type_ = Type::Object;
  return j;
}
Json Json::array() {
  Json j;
  j.type_ = Type::Array;
  return j;
}

Json& Json::operator[](const std::string& key) {
  if (type_ == Type::Null) type_ = Type::Object;
  for (auto& m : members_)
    if (m.first == key) return m.second;
  members_.emplace_back(key, Json());
  return members_.back().second;
}

Json& Json::push(Json v) {
  if (type_ == Type::Null) type_ = Type::Array;
  items_.push_back(std::move(v));
  return items_.back();
}

namespace {
void escape(std::string& out, const std::string& s) {
  out += '"';
  for (const char c : s) {
    switch (c) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\n': out += "\\n"; break;
      case '\t': out += "\\t"; break;
      case '\r': out += "\\r"; break;
      default:
        if (static_cast<unsigned char>(c) < 0x20) {
          char buf[8];
          std::snprintf(buf, sizeof buf, "\\u%04x", c);
          out += buf;
        } else {
          out += c;
        }
    }
  }
  out += '"';
}
}  // namespace

void Json::write(std::string& out, int indent, int depth) const {
  const std::string nl = indent > 0 ? "\n" : "";
  const std::string pad(static_cast<std::size_t>(indent * (depth + 1)), ' ');
  const std::string pad_end(static_cast<std::size_t>(indent * depth), ' ');
  char buf[40];
  switch (type_) {
    case Type::Null: out += "null"; break;
    case Type::Bool: out += b_ ? "true" : "false"; break;
    case Type::Integer: out += std::to_string(int_); break;
    case Type::Number:
      // Shortest text that reads back as the same double (UNIX stamps need 16 digits).
      for (int prec = 10; prec <= 17; ++prec) {
        std::snprintf(buf, sizeof buf, "%.*g", prec, num_);
        if (std::strtod(buf, nullptr) == num_) break;
      }
      out += buf;
      break;
    case Type::String: escape(out, str_); break;
    case Type::Array:
      out += '[';
      for (std::size_t i = 0; i < items_.size(); ++i) {
        out += (i ? "," : "") + nl + pad;
        items_[i].write(out, indent, depth + 1);
      }
      out += (items_.empty() ? "" : nl + pad_end) + "]";
      break;
    case Type::Object:
      out += '{';
      for (std::size_t i = 0; i < members_.size(); ++i) {
        out += (i ? "," : "") + nl + pad;
        escape(out, members_[i].first);
        out += indent > 0 ? ": " : ":";
        members_[i].second.write(out, indent, depth + 1);
      }
      out += (members_.empty() ? "" : nl + pad_end) + "}";
      break;
  }
}

std::string Json::dump(int indent) const {
  std::string out;
  write(out, indent, 0);
  return out;
}

}  // namespace slamnav::common
