#include "protocol/output/run_summary.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <limits>

#include "temp_dir.hpp"

namespace awj::protocol::output {
namespace {

using testing::read_text;
using testing::TempDir;

// A strict little JSON checker: enough to prove the output is well formed.
class JsonChecker {
 public:
  explicit JsonChecker(const std::string& text) : s_(text) {}
  bool valid() {
    skip();
    if (!value()) return false;
    skip();
    return i_ == s_.size();
  }

 private:
  void skip() {
    while (i_ < s_.size() && (s_[i_] == ' ' || s_[i_] == '\n' || s_[i_] == '\t' || s_[i_] == '\r')) ++i_;
  }
  bool literal(const char* word) {
    const std::string w(word);
    if (s_.compare(i_, w.size(), w) != 0) return false;
    i_ += w.size();
    return true;
  }
  bool string() {
    if (s_[i_] != '"') return false;
    for (++i_; i_ < s_.size(); ++i_) {
      const auto c = static_cast<unsigned char>(s_[i_]);
      if (c == '"') {
        ++i_;
        return true;
      }
      if (c < 0x20) return false;
      if (c == '\\') {
        ++i_;
        if (i_ >= s_.size()) return false;
        const char e = s_[i_];
        if (e == 'u') {
          for (int k = 0; k < 4; ++k) {
            if (++i_ >= s_.size() || !std::isxdigit(static_cast<unsigned char>(s_[i_]))) return false;
          }
        } else if (std::string("\"\\/bfnrt").find(e) == std::string::npos) {
          return false;
        }
      }
    }
    return false;
  }
  bool number() {
    const std::size_t start = i_;
    if (s_[i_] == '-') ++i_;
    while (i_ < s_.size() && (std::isdigit(static_cast<unsigned char>(s_[i_])) || s_[i_] == '.' ||
                              s_[i_] == 'e' || s_[i_] == 'E' || s_[i_] == '+' || s_[i_] == '-')) {
      ++i_;
    }
    if (i_ == start) return false;
    char* end = nullptr;
    const std::string token = s_.substr(start, i_ - start);
    std::strtod(token.c_str(), &end);
    return *end == '\0' && std::isdigit(static_cast<unsigned char>(token.back()));
  }
  template <class Item>
  bool sequence(char close, Item item) {
    ++i_;
    skip();
    if (i_ < s_.size() && s_[i_] == close) {
      ++i_;
      return true;
    }
    while (true) {
      skip();
      if (!item()) return false;
      skip();
      if (i_ >= s_.size()) return false;
      if (s_[i_] == close) {
        ++i_;
        return true;
      }
      if (s_[i_] != ',') return false;
      ++i_;
    }
  }
  bool value() {
    if (i_ >= s_.size()) return false;
    switch (s_[i_]) {
      case '{':
        return sequence('}', [&] {
          if (i_ >= s_.size() || !string()) return false;
          skip();
          if (i_ >= s_.size() || s_[i_] != ':') return false;
          ++i_;
          skip();
          return value();
        });
      case '[': return sequence(']', [&] { return value(); });
      case '"': return string();
      case 't': return literal("true");
      case 'f': return literal("false");
      case 'n': return literal("null");
      default: return number();
    }
  }
  const std::string& s_;
  std::size_t i_ = 0;
};

TEST(RunSummary, RunSummaryEscapesStringsAndWritesNonFiniteAsNull) {
  RunSummary summary;
  summary.set("case", "quote\" backslash\\ newline\n tab\t bell\x07 end");
  summary.set("nan", std::numeric_limits<double>::quiet_NaN());
  summary.set("inf", std::numeric_limits<double>::infinity());
  summary.set("third", 1.0 / 3.0);
  summary.set("windows", 42);
  summary.set("converged", true);
  summary.set("residuals", std::vector<double>{1.0, std::numeric_limits<double>::quiet_NaN(), -2.5});
  auto& timing = summary.object("timing");
  timing.set("sph_s", 12.5);
  timing.object("empty");
  summary.set("windows", std::int64_t{43});  // replaces in place, order kept

  const std::string json = summary.to_string();
  EXPECT_EQ(json,
            "{\n"
            "  \"case\": \"quote\\\" backslash\\\\ newline\\n tab\\t bell\\u0007 end\",\n"
            "  \"nan\": null,\n"
            "  \"inf\": null,\n"
            "  \"third\": 0.33333333333333331,\n"
            "  \"windows\": 43,\n"
            "  \"converged\": true,\n"
            "  \"residuals\": [1, null, -2.5],\n"
            "  \"timing\": {\n"
            "    \"sph_s\": 12.5,\n"
            "    \"empty\": {}\n"
            "  }\n"
            "}");
  EXPECT_TRUE(JsonChecker(json).valid());
  EXPECT_FALSE(JsonChecker("{\"a\": nan}").valid());  // the checker itself is strict

  TempDir dir;
  const std::string path = dir.file("summary.json");
  summary.write(path);
  EXPECT_EQ(read_text(path), json + "\n");
  if (std::system("command -v python3 >/dev/null 2>&1") == 0) {
    const std::string command =
        "python3 -c \"import json,sys; json.load(open(sys.argv[1]))\" '" + path + "'";
    EXPECT_EQ(std::system(command.c_str()), 0) << json;
  }
}

}  // namespace
}  // namespace awj::protocol::output
