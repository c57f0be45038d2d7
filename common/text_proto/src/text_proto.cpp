#include "convoy/common/text_proto.h"

#include <google/protobuf/io/tokenizer.h>

#include <cerrno>
#include <cstdio>
#include <map>
#include <memory>
#include <system_error>
#include <vector>

namespace convoy {

namespace {

void record_lines(const google::protobuf::Message& message,
                  const google::protobuf::TextFormat::ParseInfoTree& tree,
                  const std::string& prefix, std::map<std::string, int>& lines) {
  const google::protobuf::Reflection* reflection = message.GetReflection();
  std::vector<const google::protobuf::FieldDescriptor*> fields;
  reflection->ListFields(message, &fields);
  for (const google::protobuf::FieldDescriptor* field : fields) {
    const std::string path = prefix + field->name();
    const bool is_message = field->cpp_type() == google::protobuf::FieldDescriptor::CPPTYPE_MESSAGE;
    if (field->is_repeated()) {
      for (int i = 0; i < reflection->FieldSize(message, field); ++i) {
        const std::string element = path + "[" + std::to_string(i) + "]";
        const int line = tree.GetLocation(field, i).line;
        if (line >= 0) {
          lines.emplace(path, line + 1);
          lines[element] = line + 1;
        }
        const google::protobuf::TextFormat::ParseInfoTree* nested = tree.GetTreeForNested(field, i);
        if (is_message && nested != nullptr) {
          record_lines(reflection->GetRepeatedMessage(message, field, i), *nested, element + ".",
                       lines);
        }
      }
    } else {
      const int line = tree.GetLocation(field, -1).line;
      if (line >= 0) lines[path] = line + 1;
      const google::protobuf::TextFormat::ParseInfoTree* nested = tree.GetTreeForNested(field, -1);
      if (is_message && nested != nullptr) {
        record_lines(reflection->GetMessage(message, field), *nested, path + ".", lines);
      }
    }
  }
}

// Keeps the first error of the text parser, with its 1-based line and column.
class FirstErrorCollector final : public google::protobuf::io::ErrorCollector {
 public:
  void AddError(int line, google::protobuf::io::ColumnNumber column,
                const std::string& message) override {
    if (!error_.empty()) return;
    std::string located(1, ':');
    if (line >= 0) {
      located += std::to_string(line + 1);
      located += ':';
      located += std::to_string(column + 1);
      located += ':';
    }
    located += ' ';
    located += message;
    error_ = std::move(located);
  }
  void AddWarning(int, google::protobuf::io::ColumnNumber, const std::string&) override {}

  /// ":LINE:COL: message" (": message" without a location), to follow the file name.
  std::string error() const { return error_.empty() ? ": cannot parse" : error_; }

 private:
  std::string error_;
};

struct FileCloser {
  void operator()(std::FILE* f) const { std::fclose(f); }
};

std::string error_text(int error) {
  return std::error_code(error, std::generic_category()).message();
}

}  // namespace

std::string read_text_file(const std::string& path) {
  const std::unique_ptr<std::FILE, FileCloser> file(std::fopen(path.c_str(), "rb"));
  if (!file) throw TextProtoError(path + ": cannot open: " + error_text(errno));
  std::string text;
  char buf[1 << 14];
  std::size_t n = 0;
  while ((n = std::fread(buf, 1, sizeof buf, file.get())) > 0) text.append(buf, n);
  if (std::ferror(file.get()) != 0) {
    throw TextProtoError(path + ": cannot read: " + error_text(errno));
  }
  return text;
}

void parse_text_proto(const std::string& text, const std::string& source,
                      google::protobuf::Message& message,
                      google::protobuf::TextFormat::ParseInfoTree* tree) {
  FirstErrorCollector errors;
  google::protobuf::TextFormat::Parser parser;
  parser.RecordErrorsTo(&errors);
  if (tree != nullptr) parser.WriteLocationsTo(tree);
  if (!parser.ParseFromString(text, &message)) throw TextProtoError(source + errors.error());
}

std::map<std::string, int> field_lines(const google::protobuf::Message& message,
                                       const google::protobuf::TextFormat::ParseInfoTree& tree) {
  std::map<std::string, int> lines;
  record_lines(message, tree, "", lines);
  return lines;
}

}  // namespace convoy
