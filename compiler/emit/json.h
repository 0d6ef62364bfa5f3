#pragma once
/// @file
/// A minimal streaming JSON writer (objects, arrays, strings, numbers) with
/// correct escaping; enough for bondc's machine-readable outputs.

#include <ostream>
#include <string>
#include <string_view>
#include <vector>

namespace bondc {

class JsonWriter {
 public:
  explicit JsonWriter(std::ostream& out) : out_(out) {}
  JsonWriter& begin_object();
  JsonWriter& end_object();
  JsonWriter& begin_array();
  JsonWriter& end_array();
  JsonWriter& key(std::string_view k);
  JsonWriter& value(std::string_view v);
  JsonWriter& value(const char* v) { return value(std::string_view(v)); }
  JsonWriter& value(double v);
  JsonWriter& value(int v);
  JsonWriter& value(bool v);
  /// Ends the document with a newline.
  void finish() { out_ << '\n'; }

 private:
  void separate();
  void write_string(std::string_view v);
  JsonWriter& close(char bracket);
  void indent();
  std::ostream& out_;
  std::vector<bool> first_;  // per open container: no element written yet
  bool after_key_ = false;
};

}  // namespace bondc
