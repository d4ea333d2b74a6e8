#pragma once
// A small streaming JSON writer (objects, arrays, numbers, strings, bools)
// with two-space indentation. Non-finite numbers are written as null.
#include <string>
#include <vector>

namespace hierarch {

class JsonWriter {
 public:
  JsonWriter& beginObject();
  JsonWriter& endObject();
  JsonWriter& beginArray();
  JsonWriter& endArray();
  JsonWriter& key(const std::string& name);
  JsonWriter& value(double x);
  JsonWriter& value(int x);
  JsonWriter& value(bool x);
  JsonWriter& value(const std::string& s);
  JsonWriter& value(const char* s) { return value(std::string(s)); }
  template <typename Vector>
  JsonWriter& array(const Vector& x) {
    beginArray();
    for (int i = 0; i < static_cast<int>(x.size()); ++i) value(static_cast<double>(x[i]));
    return endArray();
  }
  const std::string& str() const { return out_; }

 private:
  void beforeValue();
  void newline();
  std::string out_;
  std::vector<bool> first_;  ///< Per open container: nothing written yet.
  bool after_key_ = false;
};

}  // namespace hierarch
