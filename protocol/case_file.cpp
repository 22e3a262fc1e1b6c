#include "protocol/case_file.hpp"

#include <regex>
#include <tuple>
#include <utility>

#include <google/protobuf/descriptor.h>
#include <google/protobuf/io/tokenizer.h>
#include <google/protobuf/io/zero_copy_stream_impl_lite.h>
#include <google/protobuf/text_format.h>

#include "protocol/case_checks.hpp"
#include "protocol/case_limits.hpp"
#include "protocol/input_file.hpp"

namespace awj::protocol {
namespace {

namespace gp = google::protobuf;

/// Lists the field names a message type allows, for "unknown field" errors.
std::string allowed_fields(const std::string& type_name) {
  const gp::Descriptor* d = gp::DescriptorPool::generated_pool()->FindMessageTypeByName(type_name);
  if (d == nullptr) return "";
  std::string out;
  for (int i = 0; i < d->field_count(); ++i) out += (i ? ", " : "") + d->field(i)->name();
  return out;
}

/// Lists the values an enum field of the case schema allows.
std::string allowed_values(const std::string& field_name) {
  const gp::FileDescriptor* file = cases::Case::descriptor()->file();
  for (int i = 0; i < file->message_type_count(); ++i) {
    const gp::FieldDescriptor* f = file->message_type(i)->FindFieldByName(field_name);
    if (f == nullptr || f->enum_type() == nullptr) continue;
    std::string out;
    for (int v = 0; v < f->enum_type()->value_count(); ++v) out += (v ? ", " : "") + f->enum_type()->value(v)->name();
    return out;
  }
  return "";
}

class QuietCollector : public gp::io::ErrorCollector {
 public:
  void AddError(int, int, const std::string&) override {}
};

/// Where the last token before (line, column) starts (0-based, as the
/// parser counts). The parser refuses an unknown enum value or a bad
/// boolean only when it reads the token after it, which after a comment or
/// a line break stands on a later line.
std::pair<int, int> token_before(const std::string& text, int line, int column) {
  gp::io::ArrayInputStream input(text.data(), static_cast<int>(text.size()));
  QuietCollector quiet;
  gp::io::Tokenizer tokens(&input, &quiet);
  tokens.set_comment_style(gp::io::Tokenizer::SH_COMMENT_STYLE);
  std::pair<int, int> before{line, column}, minus{-1, -1};
  while (tokens.Next()) {
    const gp::io::Tokenizer::Token& t = tokens.current();
    if (t.line > line || (t.line == line && t.column >= column)) break;
    // A negative number is two tokens: point at its sign.
    const bool signed_number = minus.first == t.line && minus.second + 1 == t.column;
    before = signed_number ? minus : std::pair<int, int>{t.line, t.column};
    minus = t.text == "-" ? std::pair<int, int>{t.line, t.column} : std::pair<int, int>{-1, -1};
  }
  return before;
}

/// Turns the parser's words into our one-line message with file:line.
class CaseErrorCollector : public gp::io::ErrorCollector {
 public:
  CaseErrorCollector(std::string file, const std::string& text) : file_(std::move(file)), text_(text) {}

  void AddError(int line, int column, const std::string& message) override {
    if (!first_.empty()) return;  // the first error is the one to fix
    std::string problem = message;
    std::smatch m;
    static const std::regex unknown(R"(Message type \"([\w.]+)\" has no field named \"(\w+)\")");
    if (std::regex_search(message, m, unknown)) {
      problem = "unknown field '" + m[2].str() + "' in " + m[1].str() +
                ". Allowed fields there: " + allowed_fields(m[1].str()) +
                ". Check the spelling against protocol/case.proto";
    } else if (static const std::regex bad_enum(R"(Unknown enumeration value of \"([^\"]*)\" for field \"(\w+)\")");
               std::regex_search(message, m, bad_enum)) {
      problem = "unknown value '" + m[1].str() + "' for " + m[2].str() + ". Allowed: " + allowed_values(m[2].str());
      std::tie(line, column) = token_before(text_, line, column);
    } else if (static const std::regex bad_bool(R"(Invalid value for boolean field \"(\w+)\". Value: \"([^\"]*)\")");
               std::regex_search(message, m, bad_bool)) {
      problem = "invalid value '" + m[2].str() + "' for " + m[1].str() + ": it takes true or false";
      std::tie(line, column) = token_before(text_, line, column);
    } else if (message.rfind("Integer out of range", 0) == 0) {
      problem = message + ": the field takes a whole number within its range (docs/cases.md)";
    } else if (message.find("Expected") != std::string::npos) {
      problem = "wrong type or syntax: " + message +
                ". Numbers are plain decimals (1e-3), strings are quoted, messages use { }";
    }
    first_ = file_ + ":" + std::to_string(line + 1) + ":" + std::to_string(column + 1) + ": " + problem;
  }
  void AddWarning(int, int, const std::string&) override {}

  const std::string& first() const { return first_; }

 private:
  std::string file_;
  const std::string& text_;
  std::string first_;
};

}  // namespace

cases::Case parse_case(const std::string& text, const std::string& name) {
  cases::Case c;
  gp::TextFormat::ParseInfoTree tree;
  CaseErrorCollector errors(name, text);
  gp::TextFormat::Parser parser;
  parser.RecordErrorsTo(&errors);
  parser.WriteLocationsTo(&tree);
  parser.AllowPartialMessage(true);
  if (!parser.ParseFromString(text, &c)) {
    throw CaseError(errors.first().empty() ? name + ": the case could not be parsed" : errors.first());
  }
  check_and_complete(c, tree, name);
  return c;
}

cases::Case load_case(const std::string& path) {
  std::uintmax_t size = 0;
  const std::string problem = input_file_problem(path, kMaxCaseFileBytes, "the case file", &size);
  if (!problem.empty()) {
    throw CaseError(path + ": " + problem + ". Give the path of a .textproto file, e.g. cases/jet_on_plate.textproto");
  }
  return parse_case(read_input_file(path, size), path);
}

void embed_mesh_file(cases::FemCase& fem) {
  if (!fem.has_gmsh() || fem.gmsh().has_content()) return;
  const std::string& path = fem.gmsh().file();
  std::uintmax_t size = 0;
  if (const std::string why = input_file_problem(path, kMaxGmshFileBytes, "the Gmsh mesh", &size); !why.empty())
    throw CaseError("fem.gmsh.file = " + path + ": " + why);
  fem.mutable_gmsh()->set_content(read_input_file(path, size));
}

}  // namespace awj::protocol
