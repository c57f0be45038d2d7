#include "convoy/mission/mission_loader.h"

#include <google/protobuf/text_format.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <functional>
#include <map>
#include <memory>
#include <stdexcept>
#include <string_view>
#include <system_error>
#include <type_traits>
#include <utility>

#include "convoy/common/param_fields.h"
#include "convoy/common/text_proto.h"
#include "convoy/common/validation.h"
#include "mission.pb.h"

namespace convoy::mission {

namespace {

namespace pb = convoy::mission_pb;
using behaviours::Point2;
using google::protobuf::FieldDescriptor;
using google::protobuf::Message;
using google::protobuf::RepeatedPtrField;
using google::protobuf::TextFormat;

std::string quoted(std::string_view text) {
  return quote_value(text);
}

bool is_space(char c) {
  return c == ' ' || c == '\t' || c == '\n' || c == '\r';
}

std::string_view trim(std::string_view s) {
  while (!s.empty() && is_space(s.front())) s.remove_prefix(1);
  while (!s.empty() && is_space(s.back())) s.remove_suffix(1);
  return s;
}

bool parse_finite(std::string_view s, double& out) {
  s = trim(s);
  if (s.empty()) return false;
  const auto res = std::from_chars(s.data(), s.data() + s.size(), out);
  return res.ec == std::errc() && res.ptr == s.data() + s.size() && std::isfinite(out);
}

// Config keys of structure (not parameters) whose mission-file field has another name.
struct KeyRename {
  std::string_view config_key;
  std::string_view file_key;
};

constexpr KeyRename kStructureRenames[] = {
    {"vehicles", "vehicle"},
    {"waypoint.points", "circuit"},
};

// key is prefix, or prefix followed by a ".field" or "[index]" component.
bool has_component_prefix(std::string_view key, std::string_view prefix) {
  if (!key.starts_with(prefix)) return false;
  return key.size() == prefix.size() || key[prefix.size()] == '.' || key[prefix.size()] == '[';
}

// One MissionConfig parameter, bound to a config being filled: sets it from a field of the
// parsed file, or shows its value (the schema's default).
struct Param {
  bool (*accepts)(const FieldDescriptor*) = nullptr;
  std::function<std::string(const Message&, const FieldDescriptor*)> set;  ///< "" or the rule
  std::function<std::string()> show;
  FieldRule rule;
  const char* type = "";
};

std::string lower(std::string text) {
  for (char& c : text) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return text;
}

// "must be A, B or C": the enum's values, those named *_UNSPECIFIED (never valid) left out.
std::string allowed_values(const google::protobuf::EnumDescriptor* e) {
  std::vector<std::string> names;
  for (int i = 0; i < e->value_count(); ++i) {
    const std::string& n = e->value(i)->name();
    if (!n.ends_with("_UNSPECIFIED")) names.push_back(n);
  }
  std::string out = "must be ";
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (i > 0) out += i + 1 == names.size() ? " or " : ", ";
    out += names[i];
  }
  return out;
}

template <class T>
Param make_param(T& member, FieldRule rule) {
  using FD = FieldDescriptor;
  Param p;
  p.rule = rule;
  if constexpr (std::is_same_v<T, double>) {
    p.type = "double";
    p.accepts = [](const FD* f) { return f->cpp_type() == FD::CPPTYPE_DOUBLE; };
    p.set = [&member](const Message& m, const FD* f) {
      member = m.GetReflection()->GetDouble(m, f);
      return std::string();
    };
    p.show = [&member] { return format_value(member); };
  } else if constexpr (std::is_same_v<T, int>) {
    p.type = "int32";
    p.accepts = [](const FD* f) { return f->cpp_type() == FD::CPPTYPE_INT32; };
    p.set = [&member](const Message& m, const FD* f) {
      member = m.GetReflection()->GetInt32(m, f);
      return std::string();
    };
    p.show = [&member] { return std::to_string(member); };
  } else if constexpr (std::is_same_v<T, bool>) {
    p.type = "bool";
    p.accepts = [](const FD* f) { return f->cpp_type() == FD::CPPTYPE_BOOL; };
    p.set = [&member](const Message& m, const FD* f) {
      member = m.GetReflection()->GetBool(m, f);
      return std::string();
    };
    p.show = [&member] { return std::string(member ? "true" : "false"); };
  } else if constexpr (std::is_same_v<T, std::uint64_t>) {
    p.type = "uint64";
    p.accepts = [](const FD* f) { return f->cpp_type() == FD::CPPTYPE_UINT64; };
    p.set = [&member](const Message& m, const FD* f) {
      member = m.GetReflection()->GetUInt64(m, f);
      return std::string();
    };
    p.show = [&member] { return std::to_string(member); };
  } else if constexpr (std::is_same_v<T, std::string>) {
    p.type = "string";
    p.accepts = [](const FD* f) { return f->cpp_type() == FD::CPPTYPE_STRING; };
    p.set = [&member](const Message& m, const FD* f) {
      member = m.GetReflection()->GetString(m, f);
      return std::string();
    };
    p.show = [&member] { return quote_value(member); };
  } else if constexpr (std::is_enum_v<T>) {
    p.type = "enum";
    p.accepts = [](const FD* f) { return f->cpp_type() == FD::CPPTYPE_ENUM; };
    p.set = [&member](const Message& m, const FD* f) {
      const auto* v = f->enum_type()->FindValueByNumber(m.GetReflection()->GetEnumValue(m, f));
      if (v == nullptr || v->name().ends_with("_UNSPECIFIED") ||
          !from_string(lower(v->name()), member)) {
        return allowed_values(f->enum_type());
      }
      return std::string();
    };
    p.show = [&member] { return std::string(to_string(member)); };
  } else {
    static_assert(sizeof(T) == 0, "a parameter type the mission loader cannot read");
  }
  return p;
}

// Binds every parameter of a config (its fields(), recursively) by key.
class Binder {
 public:
  Binder(std::map<std::string, Param>& out, std::string prefix)
      : out_(out), prefix_(std::move(prefix)) {}

  template <class T>
  void operator()(const char* name, T& member, FieldRule rule = {}) {
    const std::string key = prefix_.empty() ? std::string(name) : prefix_ + "." + name;
    if constexpr (HasFields<T>) {
      T::fields(member, Binder(out_, key));
    } else {
      out_[key] = make_param(member, rule);
    }
  }

 private:
  std::map<std::string, Param>& out_;
  std::string prefix_;
};

std::map<std::string, Param> bind(MissionConfig& cfg) {
  std::map<std::string, Param> params;
  MissionConfig::fields(cfg, Binder(params, ""));
  return params;
}

// The schema's word on one field of mission.proto.
std::vector<std::string> keys_of(const FieldDescriptor* f, const std::string& path) {
  const google::protobuf::FieldOptions& o = f->options();
  std::vector<std::string> keys;
  for (int i = 0; i < o.ExtensionSize(pb::key); ++i) keys.push_back(o.GetExtension(pb::key, i));
  if (keys.empty()) keys.push_back(path);
  return keys;
}

std::string used_by_of(const FieldDescriptor* f) {
  const std::string& own = f->options().GetExtension(pb::used_by);
  if (!own.empty()) return own;
  return f->containing_type()->options().GetExtension(pb::group_used_by);
}

bool structural(const FieldDescriptor* f) {
  return f->options().GetExtension(pb::structural);
}

// Calls visit(field, path) for every parameter field of the schema (not structure), through
// nested messages.
template <class Visit>
void for_each_schema_field(const google::protobuf::Descriptor* d, const std::string& prefix,
                           Visit&& visit) {
  for (int i = 0; i < d->field_count(); ++i) {
    const FieldDescriptor* f = d->field(i);
    if (structural(f)) continue;
    const std::string path = prefix + f->name();
    if (f->cpp_type() == FieldDescriptor::CPPTYPE_MESSAGE) {
      for_each_schema_field(f->message_type(), path + ".", visit);
    } else {
      visit(f, path);
    }
  }
}

// Checks the schema against the C++ parameters once: every field sets parameters that exist,
// of its type. A mismatch is a bug of this build, not of a mission file.
void check_schema(const std::map<std::string, Param>& params) {
  for_each_schema_field(
      pb::Mission::descriptor(), "", [&](const FieldDescriptor* f, const std::string& path) {
        if (f->is_repeated()) {
          throw std::logic_error("mission.proto: " + path + ": a repeated parameter field");
        }
        for (const std::string& key : keys_of(f, path)) {
          const auto it = params.find(key);
          if (it == params.end()) {
            throw std::logic_error("mission.proto: " + path + " sets " + key +
                                   ", which MissionConfig::fields() does not list");
          }
          if (!it->second.accepts(f)) {
            throw std::logic_error("mission.proto: " + path + " (" + f->type_name() +
                                   ") cannot set " + key + " (" + it->second.type + ")");
          }
        }
      });
}

// The text of a set scalar field's value, for error messages.
std::string value_text(const Message& m, const FieldDescriptor* f) {
  const google::protobuf::Reflection* r = m.GetReflection();
  switch (f->cpp_type()) {
    case FieldDescriptor::CPPTYPE_DOUBLE: return format_value(r->GetDouble(m, f));
    case FieldDescriptor::CPPTYPE_INT32: return std::to_string(r->GetInt32(m, f));
    case FieldDescriptor::CPPTYPE_UINT64: return std::to_string(r->GetUInt64(m, f));
    case FieldDescriptor::CPPTYPE_BOOL: return r->GetBool(m, f) ? "true" : "false";
    case FieldDescriptor::CPPTYPE_STRING: return quote_value(r->GetString(m, f));
    case FieldDescriptor::CPPTYPE_ENUM: {
      const int number = r->GetEnumValue(m, f);
      const auto* v = f->enum_type()->FindValueByNumber(number);
      return v == nullptr ? std::to_string(number) : v->name();
    }
    default: return "?";
  }
}

std::vector<behaviours::Policy> parse_policies(const std::string& text) {
  std::vector<behaviours::Policy> out;
  std::size_t start = 0;
  while (start < text.size()) {
    const std::size_t end = std::min(text.find(' ', start), text.size());
    const std::string word = text.substr(start, end - start);
    behaviours::Policy p{};
    if (!word.empty() && word != "none") {
      if (!from_string(word, p)) {
        throw std::logic_error("mission.proto: used_by names no policy: " + word);
      }
      out.push_back(p);
    }
    start = end + 1;
  }
  return out;
}

// Turns a parsed mission file into a validated MissionConfig; every error names the file and,
// where the field is in the file, its line.
class MissionReader {
 public:
  MissionReader(std::string source, const pb::Mission& file, const TextFormat::ParseInfoTree& tree)
      : source_(std::move(source)), file_(file) {
    lines_ = field_lines(file_, tree);
  }

  MissionConfig read() const {
    MissionConfig cfg;
    std::map<std::string, Param> params = bind(cfg);
    static const bool checked = (check_schema(params), true);
    (void)checked;
    read_parameters(file_, "", params, cfg);

    for (const pb::Vehicle& v : file_.vehicle()) {
      VehicleStart start;
      if (v.has_name()) start.name = v.name();
      if (v.has_x_m()) start.x_m = v.x_m();
      if (v.has_y_m()) start.y_m = v.y_m();
      if (v.has_heading_deg()) start.heading_deg = v.heading_deg();
      if (v.has_start_s()) start.start_s = v.start_s();
      if (v.has_home()) start.home = Point2{v.home().x_m(), v.home().y_m()};
      cfg.vehicles.push_back(start);
    }
    cfg.waypoint.points = read_points(file_.circuit(), file_.has_circuit_points(),
                                      file_.circuit_points(), "circuit", "circuit_points");
    const pb::OpRegion& region = file_.op_region();
    cfg.op_region.polygon =
        read_points(region.polygon(), region.has_polygon_points(), region.polygon_points(),
                    "op_region.polygon", "op_region.polygon_points");
    cfg.environment.seed = cfg.seed;

    try {
      cfg.validate();
    } catch (const ConfigError& e) {
      fail_from_config(e.what());
    }
    return cfg;
  }

 private:
  std::vector<Point2> read_points(const RepeatedPtrField<pb::Point>& list, bool has_string,
                                  const std::string& text, const std::string& list_key,
                                  const std::string& string_key) const {
    if (has_string && !list.empty()) {
      fail_at(string_key, string_key + " = " + quoted(text) + ": give either " + list_key +
                              " points or " + string_key + ", not both");
    }
    if (has_string) {
      try {
        return parse_point_string(text, string_key);
      } catch (const ConfigError& e) {
        fail_at(string_key, e.what());
      }
    }
    std::vector<Point2> points;
    for (const pb::Point& p : list) {
      Point2 point;
      if (p.has_x_m()) point.x_m = p.x_m();
      if (p.has_y_m()) point.y_m = p.y_m();
      points.push_back(point);
    }
    return points;
  }

  // Every parameter field set in `message` (path prefix `prefix`), generically: each sets the
  // parameters its schema keys name.
  void read_parameters(const Message& message, const std::string& prefix,
                       std::map<std::string, Param>& params, MissionConfig& cfg) const {
    const google::protobuf::Reflection* r = message.GetReflection();
    std::vector<const FieldDescriptor*> fields;
    r->ListFields(message, &fields);
    for (const FieldDescriptor* f : fields) {
      if (structural(f)) continue;
      const std::string path = prefix + f->name();
      if (f->cpp_type() == FieldDescriptor::CPPTYPE_MESSAGE) {
        read_parameters(r->GetMessage(message, f), path + ".", params, cfg);
        continue;
      }
      for (const std::string& key : keys_of(f, path)) {
        const std::string rule = params.at(key).set(message, f);
        if (!rule.empty()) fail_at(path, path + " = " + value_text(message, f) + ": " + rule);
      }
      const std::string used_by = used_by_of(f);
      if (!used_by.empty()) {
        std::string where = source_;
        if (const int line = line_of(path); line > 0) {
          where += ':';  // (one append at a time: GCC 12 warns wrongly of "...:" + to_string)
          where += std::to_string(line);
        }
        cfg.policy_scoped.push_back({where, path, parse_policies(used_by)});
      }
    }
  }

  // The mission-file field a config key (as validate() names it) came from.
  std::string file_key_for(std::string_view config_key) const {
    // A point of a point string: the string, and which point ("[2]") where the key says.
    const auto point_of = [&config_key](std::string_view prefix, std::string name) {
      const std::string_view rest = config_key.substr(prefix.size());
      if (rest.starts_with('[')) name += rest.substr(0, rest.find(']') + 1);
      return name;
    };
    if (file_.has_circuit_points() && has_component_prefix(config_key, "waypoint.points")) {
      return point_of("waypoint.points", "circuit_points");
    }
    if (file_.op_region().has_polygon_points() &&
        has_component_prefix(config_key, "op_region.polygon")) {
      return point_of("op_region.polygon", "op_region.polygon_points");
    }
    for (const KeyRename& rename : kStructureRenames) {
      if (has_component_prefix(config_key, rename.config_key)) {
        return std::string(rename.file_key) +
               std::string(config_key.substr(rename.config_key.size()));
      }
    }
    // The schema's field that sets this key (the one set in the file, if several do).
    std::string found;
    for_each_schema_field(pb::Mission::descriptor(), "",
                          [&](const FieldDescriptor* f, const std::string& path) {
                            for (const std::string& key : keys_of(f, path)) {
                              if (key == config_key && (found.empty() || line_of(path) > 0)) {
                                found = path;
                              }
                            }
                          });
    return found.empty() ? std::string(config_key) : found;
  }

  // The line of file_key, else of its closest enclosing field in the file; 0 if none.
  int line_of(std::string file_key) const {
    while (!file_key.empty()) {
      const auto it = lines_.find(file_key);
      if (it != lines_.end()) return it->second;
      const std::size_t cut = file_key.find_last_of(".[");
      if (cut == std::string::npos) break;
      file_key.resize(cut);
    }
    return 0;
  }

  [[noreturn]] void fail_at(const std::string& file_key, const std::string& message) const {
    const int line = line_of(file_key);
    if (line > 0) throw MissionError(source_ + ":" + std::to_string(line) + ": " + message);
    throw MissionError(source_ + ": " + message);
  }

  // Rewrites "config.key = VALUE: RULE" from a validate() into the mission file's terms.
  [[noreturn]] void fail_from_config(const std::string& message) const {
    const std::size_t eq = message.find(" = ");
    if (eq == std::string::npos) throw MissionError(source_ + ": " + message);
    const std::string file_key = file_key_for(std::string_view(message).substr(0, eq));
    fail_at(file_key, file_key + message.substr(eq));
  }

  std::string source_;
  const pb::Mission& file_;
  std::map<std::string, int> lines_;
};

}  // namespace

std::vector<Point2> parse_point_string(const std::string& text, const std::string& key) {
  std::vector<Point2> points;
  if (trim(text).empty()) return points;
  std::string_view rest(text);
  for (std::size_t index = 1;; ++index) {
    const std::size_t colon = rest.find(':');
    const std::string_view token = rest.substr(0, colon);
    const std::string rule = "point " + std::to_string(index);
    if (trim(token).empty()) {
      throw ConfigError(key + " = " + quoted(trim(token)) + ": " + rule + " is empty");
    }
    const std::size_t comma = token.find(',');
    Point2 point;
    if (comma == std::string_view::npos || token.find(',', comma + 1) != std::string_view::npos ||
        !parse_finite(token.substr(0, comma), point.x_m) ||
        !parse_finite(token.substr(comma + 1), point.y_m)) {
      throw ConfigError(key + " = " + quoted(trim(token)) + ": " + rule +
                        " must be \"x,y\" with two finite numbers");
    }
    points.push_back(point);
    if (colon == std::string_view::npos) break;
    rest.remove_prefix(colon + 1);
  }
  return points;
}

std::vector<SchemaField> mission_schema() {
  MissionConfig defaults;
  const std::map<std::string, Param> params = bind(defaults);
  check_schema(params);
  std::vector<SchemaField> out;
  for_each_schema_field(pb::Mission::descriptor(), "",
                        [&](const FieldDescriptor* f, const std::string& path) {
                          SchemaField s;
                          s.field = path;
                          s.keys = keys_of(f, path);
                          const Param& p = params.at(s.keys.front());
                          s.type = p.type;
                          s.default_value = p.show();
                          s.rule = p.rule.describe();
                          s.used_by = used_by_of(f);
                          out.push_back(std::move(s));
                        });
  return out;
}

MissionConfig parse_mission(const std::string& text, const std::string& source_name) {
  pb::Mission file;
  TextFormat::ParseInfoTree tree;
  try {
    parse_text_proto(text, source_name, file, &tree);
  } catch (const TextProtoError& e) {
    throw MissionError(e.what());
  }
  return MissionReader(source_name, file, tree).read();
}

MissionConfig load_mission(const std::string& path) {
  std::string text;
  try {
    text = read_text_file(path);
  } catch (const TextProtoError& e) {
    throw MissionError(e.what());
  }
  return parse_mission(text, path);
}

}  // namespace convoy::mission
