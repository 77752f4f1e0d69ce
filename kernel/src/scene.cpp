// Scene loading, overrides, validation against plugin declarations, and the
// resolved scene. Every error names file:line:column and the dotted key.
#include "scincus/number_text.h"
#include "scincus/scene.h"

#include <yaml-cpp/yaml.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <set>

#include "expression.h"

namespace scincus {

struct Scene::Impl {
  std::string path;
  YAML::Node root;
  // Dotted key -> the assignment that set it (for error locations).
  std::map<std::string, std::string> overrides;
  std::map<std::string, std::string> param_overrides;  // parameter -> value text
};

namespace {

const std::vector<std::string> kTopLevelKeys = {"name",  "description", "params",   "world",
                                                "robot", "gait",        "contacts", "sensors"};

std::string join_key(const std::string& path, const std::string& key) {
  return path.empty() ? key : path + "." + key;
}

std::string format_number(double v) {
  char buf[40];
  // Whole numbers as integers ("200000", not "2e+05") keep resolved scenes readable.
  if (v == std::floor(v) && std::fabs(v) < 1e15) {
    std::snprintf(buf, sizeof buf, "%.0f", v);
    return buf;
  }
  return shortest_number_text(v);
}

bool parse_real(const std::string& text, double& out) {
  if (text.empty()) return false;
  const char* begin = text.c_str();
  char* end = nullptr;
  errno = 0;
  out = std::strtod(begin, &end);
  while (*end == ' ') ++end;
  return end != begin && *end == '\0' && errno != ERANGE && std::isfinite(out);
}

bool parse_int(const std::string& text, long long& out) {
  if (text.empty()) return false;
  const char* begin = text.c_str();
  char* end = nullptr;
  errno = 0;
  out = std::strtoll(begin, &end, 10);
  if (end != begin && *end == '\0' && errno != ERANGE) return true;
  double d;
  // "7.0" (or an expression's result) is accepted where it is a whole number.
  if (parse_real(text, d) && d == std::floor(d) && std::fabs(d) < 9e15) {
    out = static_cast<long long>(d);
    return true;
  }
  return false;
}

// Context for one validation pass.
struct Resolver {
  const Scene::Impl& scene;
  const Registry& registry;
  std::map<std::string, double> params;

  SourceLocation where(const YAML::Node& node, const std::string& key) const {
    auto it = scene.overrides.find(key);
    if (it != scene.overrides.end()) return SourceLocation{"--set " + it->second, 0, 0};
    SourceLocation loc{scene.path, 0, 0};
    if (node.IsDefined() && node.Mark().line >= 0) {
      loc.line = node.Mark().line + 1;
      loc.column = node.Mark().column + 1;
    }
    return loc;
  }

  [[noreturn]] void fail(const YAML::Node& node, const std::string& key, const std::string& message) const {
    throw InputError(where(node, key), key, message);
  }

  // `${...}` in a scalar: the whole scalar an expression gives a number;
  // expressions inside text are replaced by their values.
  std::string substitute(const YAML::Node& node, const std::string& key) const {
    std::string text = node.Scalar();
    if (text.find("${") == std::string::npos) return text;
    std::string out;
    size_t pos = 0;
    while (pos < text.size()) {
      size_t open = text.find("${", pos);
      if (open == std::string::npos) {
        out += text.substr(pos);
        break;
      }
      size_t close = text.find('}', open);
      if (close == std::string::npos) fail(node, key, "unterminated '${' in '" + text + "'");
      out += text.substr(pos, open - pos);
      std::string expr = text.substr(open + 2, close - open - 2);
      try {
        out += format_number(evaluate_expression(expr, params));
      } catch (const ExpressionError& e) {
        fail(node, key, e.what());
      }
      pos = close + 1;
    }
    return out;
  }

  std::string scalar(const YAML::Node& node, const std::string& key, const ParamDecl& decl) const {
    if (!node.IsScalar())
      fail(node, key, std::string("expected a ") + param_type_name(decl.type) + ", got " +
                          (node.IsMap() ? "a mapping" : node.IsSequence() ? "a list" : "nothing"));
    return substitute(node, key);
  }

  double real_value(const YAML::Node& node, const std::string& key, const ParamDecl& decl) const {
    std::string text = scalar(node, key, decl);
    double v;
    if (!parse_real(text, v)) fail(node, key, "expected a number" + unit_suffix(decl) + ", got '" + text + "'");
    check_range(node, key, decl, v);
    return v;
  }

  static std::string unit_suffix(const ParamDecl& decl) {
    return decl.unit.empty() || decl.unit == "1" ? "" : " (" + decl.unit + ")";
  }

  void check_range(const YAML::Node& node, const std::string& key, const ParamDecl& decl, double v) const {
    bool low = decl.min_exclusive ? v <= decl.min : v < decl.min;
    if (low || v > decl.max) {
      std::string range = std::string(decl.min_exclusive ? "(" : "[") + format_number(decl.min) + ", " +
                          format_number(decl.max) + "]";
      fail(node, key, "value " + format_number(v) + " is out of range " + range + unit_suffix(decl));
    }
  }

  Value convert(const YAML::Node& node, const std::string& key, const ParamDecl& decl) const {
    switch (decl.type) {
      case ParamType::Real:
        return real_value(node, key, decl);
      case ParamType::Int: {
        std::string text = scalar(node, key, decl);
        long long v;
        if (!parse_int(text, v)) fail(node, key, "expected an integer, got '" + text + "'");
        check_range(node, key, decl, static_cast<double>(v));
        return v;
      }
      case ParamType::Bool: {
        std::string text = scalar(node, key, decl);
        if (text == "true" || text == "yes" || text == "on") return true;
        if (text == "false" || text == "no" || text == "off") return false;
        fail(node, key, "expected true or false, got '" + text + "'");
      }
      case ParamType::String:
        return scalar(node, key, decl);
      case ParamType::Choice: {
        std::string text = scalar(node, key, decl);
        for (const auto& c : decl.choices)
          if (c == text) return text;
        std::string list;
        for (const auto& c : decl.choices) list += (list.empty() ? "" : ", ") + c;
        std::string hint = closest_match(text, decl.choices);
        fail(node, key, "'" + text + "' is not one of " + list + (hint.empty() ? "" : " (did you mean '" + hint + "'?)"));
      }
      case ParamType::Vec3:
      case ParamType::RealList: {
        if (!node.IsSequence()) fail(node, key, std::string("expected a list of numbers") + unit_suffix(decl));
        if (decl.type == ParamType::Vec3 && node.size() != 3)
          fail(node, key, "expected 3 numbers [x, y, z], got " + std::to_string(node.size()));
        std::vector<double> values;
        for (size_t i = 0; i < node.size(); ++i)
          values.push_back(real_value(node[i], key + "." + std::to_string(i), decl));
        if (decl.type == ParamType::Vec3) return Vec3(values[0], values[1], values[2]);
        return values;
      }
      case ParamType::Record: {
        auto set = std::make_shared<ParamSet>();
        validate_mapping(node, key, decl.children, *set);
        return set;
      }
      case ParamType::RecordList: {
        if (!node.IsSequence()) fail(node, key, "expected a list of mappings");
        std::vector<std::shared_ptr<ParamSet>> list;
        for (size_t i = 0; i < node.size(); ++i) {
          auto set = std::make_shared<ParamSet>();
          validate_mapping(node[i], key + "." + std::to_string(i), decl.children, *set);
          list.push_back(set);
        }
        return list;
      }
      case ParamType::Plugin:
        return plugin_set(node, key, decl.plugin_kind, decl.default_plugin);
    }
    fail(node, key, "unsupported parameter type");
  }

  Value default_for(const ParamDecl& decl, const std::string& key) const {
    if (decl.type == ParamType::Record) {
      auto set = std::make_shared<ParamSet>();
      validate_mapping(YAML::Node(YAML::NodeType::Map), key, decl.children, *set);
      return set;
    }
    if (decl.type == ParamType::Plugin && !decl.default_plugin.empty())
      return plugin_set(YAML::Node(YAML::NodeType::Map), key, decl.plugin_kind, decl.default_plugin);
    return *decl.default_value;
  }

  void validate_mapping(const YAML::Node& node, const std::string& path, const std::vector<ParamDecl>& decls,
                        ParamSet& out, const std::set<std::string>& extra_keys = {}) const {
    if (!node.IsMap() && !(node.IsNull() && !node.IsDefined()) && !node.IsNull())
      fail(node, path, "expected a mapping of parameters");
    out.path = path;
    out.location = where(node, path);
    std::vector<std::string> names;
    for (const auto& d : decls) names.push_back(d.name);
    std::set<std::string> seen;
    if (node.IsMap()) {
      for (auto it = node.begin(); it != node.end(); ++it) {
        std::string name = it->first.Scalar();
        std::string key = join_key(path, name);
        if (extra_keys.count(name)) continue;
        const ParamDecl* decl = nullptr;
        for (const auto& d : decls)
          if (d.name == name) decl = &d;
        if (!decl) {
          std::string hint = closest_match(name, names);
          std::string msg = "unknown key";
          if (!hint.empty()) msg += " (did you mean '" + hint + "'?)";
          else if (!names.empty()) {
            msg += "; known keys:";
            for (const auto& n : names) msg += " " + n;
          }
          fail(it->first, key, msg);
        }
        seen.insert(name);
        out.set(name, convert(it->second, key, *decl), where(it->second, key));
      }
    }
    for (const auto& d : decls) {
      if (seen.count(d.name)) continue;
      std::string key = join_key(path, d.name);
      if (d.default_value || d.type == ParamType::Record ||
          (d.type == ParamType::Plugin && !d.default_plugin.empty())) {
        out.set(d.name, default_for(d, key), out.location);
      } else if (!d.optional) {
        fail(node, key, "missing required key '" + d.name + "'" + (d.doc.empty() ? "" : " (" + d.doc + ")"));
      }
    }
  }

  std::shared_ptr<ParamSet> plugin_set(const YAML::Node& node, const std::string& path, const std::string& kind,
                                       const std::string& default_type) const {
    if (node.IsDefined() && !node.IsNull() && !node.IsMap())
      fail(node, path, "expected a mapping with 'type:' naming a " + kind + " plugin");
    std::string type = default_type;
    YAML::Node type_node;
    if (node.IsMap() && node["type"]) {
      type_node = node["type"];
      type = type_node.IsScalar() ? substitute(type_node, join_key(path, "type")) : "";
    }
    if (type.empty()) fail(node, join_key(path, "type"), "missing required key 'type' (a " + kind + " plugin name)");
    const PluginInfo* info = registry.find(kind, type);
    if (!info) {
      std::vector<std::string> names = registry.names_of_kind(kind);
      std::string hint = closest_match(type, names);
      std::string msg = "no " + kind + " plugin named '" + type + "'";
      if (!hint.empty()) msg += " (did you mean '" + hint + "'?)";
      else {
        msg += "; available:";
        for (const auto& n : names) msg += " " + n;
      }
      fail(type_node.IsDefined() ? type_node : node, join_key(path, "type"), msg);
    }
    auto set = std::make_shared<ParamSet>();
    validate_mapping(node, path, info->params, *set, {"type"});
    set->type_name = type;
    return set;
  }
};

std::vector<ParamDecl> world_decls() {
  return {
      real_param("dt_s", 1e-3, "s", "time step of the world (multibody and contacts)").above(0).range(0, 1),
      required_real_param("duration_s", "s", "simulated time of the run").above(0),
      vec3_param("gravity_m_s2", Vec3(0, 0, -9.81), "m s^-2", "gravitational acceleration"),
      int_param("solver_iterations", 100, "multibody constraint solver iterations per step").range(1, 10000),
      vec3_param("domain_min_m", Vec3(-100, -100, -100), "m", "a body leaving this box stops the run"),
      vec3_param("domain_max_m", Vec3(100, 100, 100), "m", "a body leaving this box stops the run"),
  };
}

// Emits a validated ParamSet as YAML.
void emit_value(YAML::Emitter& out, const Value& v);
void emit_set(YAML::Emitter& out, const ParamSet& set) {
  out << YAML::BeginMap;
  if (!set.type_name.empty()) out << YAML::Key << "type" << YAML::Value << set.type_name;
  for (const auto& [name, value] : set.values()) {
    if (std::holds_alternative<std::monostate>(value)) continue;
    out << YAML::Key << name << YAML::Value;
    emit_value(out, value);
  }
  out << YAML::EndMap;
}
void emit_value(YAML::Emitter& out, const Value& v) {
  if (auto d = std::get_if<double>(&v)) out << format_number(*d);
  else if (auto i = std::get_if<long long>(&v)) out << *i;
  else if (auto b = std::get_if<bool>(&v)) out << (*b ? "true" : "false");
  else if (auto s = std::get_if<std::string>(&v)) out << YAML::DoubleQuoted << *s;
  else if (auto x = std::get_if<Vec3>(&v))
    out << YAML::Flow << YAML::BeginSeq << format_number(x->x()) << format_number(x->y()) << format_number(x->z())
        << YAML::EndSeq;
  else if (auto l = std::get_if<std::vector<double>>(&v)) {
    out << YAML::Flow << YAML::BeginSeq;
    for (double d : *l) out << format_number(d);
    out << YAML::EndSeq;
  } else if (auto p = std::get_if<std::shared_ptr<ParamSet>>(&v)) emit_set(out, **p);
  else if (auto list = std::get_if<std::vector<std::shared_ptr<ParamSet>>>(&v)) {
    out << YAML::BeginSeq;
    for (const auto& p : *list) emit_set(out, *p);
    out << YAML::EndSeq;
  }
}

std::vector<std::string> split_dots(const std::string& key) {
  std::vector<std::string> parts;
  size_t start = 0;
  for (;;) {
    size_t dot = key.find('.', start);
    parts.push_back(key.substr(start, dot == std::string::npos ? std::string::npos : dot - start));
    if (dot == std::string::npos) break;
    start = dot + 1;
  }
  return parts;
}

InputError yaml_error(const std::string& path, const YAML::Exception& e) {
  std::string msg = e.msg;
  // `{` and `}` are YAML's flow indicators: an unquoted ${...} inside [...]
  // or {...} ends the flow early, and the parser's own message does not say why.
  if (msg.find("flow") != std::string::npos)
    msg += " (a ${...} inside [...] or {...} must be quoted: \"${...}\")";
  return InputError(SourceLocation{path, e.mark.line + 1, e.mark.column + 1}, "", msg);
}

}  // namespace

Scene::Scene() : impl_(new Impl) {}
Scene::~Scene() = default;
// A YAML::Node is a handle: assigning into it writes through to the tree it
// shares, so copies rebind their handle to a deep clone.
Scene::Scene(const Scene& o) : impl_(new Impl(*o.impl_)) { impl_->root.reset(YAML::Clone(o.impl_->root)); }
Scene& Scene::operator=(const Scene& o) {
  if (this != &o) {
    impl_->path = o.impl_->path;
    impl_->overrides = o.impl_->overrides;
    impl_->param_overrides = o.impl_->param_overrides;
    impl_->root.reset(YAML::Clone(o.impl_->root));
  }
  return *this;
}

Scene Scene::load_file(const std::string& path) {
  Scene s;
  s.impl_->path = path;
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (!f) throw InputError(path + ": cannot open scene file: " + std::strerror(errno));
  std::fclose(f);
  try {
    s.impl_->root = YAML::LoadFile(path);
  } catch (const YAML::Exception& e) {
    throw yaml_error(path, e);
  }
  if (!s.impl_->root.IsMap()) throw InputError(SourceLocation{path, 1, 1}, "", "a scene is a YAML mapping");
  return s;
}

Scene Scene::load_string(const std::string& yaml_text, const std::string& name) {
  Scene s;
  s.impl_->path = name;
  try {
    s.impl_->root = YAML::Load(yaml_text);
  } catch (const YAML::Exception& e) {
    throw yaml_error(name, e);
  }
  if (!s.impl_->root.IsMap()) throw InputError(SourceLocation{name, 1, 1}, "", "a scene is a YAML mapping");
  return s;
}

const std::string& Scene::path() const { return impl_->path; }

std::string Scene::name() const {
  const YAML::Node& root = impl_->root;
  if (root["name"] && root["name"].IsScalar()) return root["name"].Scalar();
  std::string p = impl_->path;
  auto slash = p.rfind('/');
  if (slash != std::string::npos) p = p.substr(slash + 1);
  auto dot = p.rfind('.');
  return dot == std::string::npos ? p : p.substr(0, dot);
}

void Scene::set_assignment(const std::string& assignment) {
  auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0)
    throw InputError(SourceLocation{"--set " + assignment, 0, 0}, assignment, "expected KEY=VALUE");
  set(assignment.substr(0, eq), assignment.substr(eq + 1));
}

void Scene::set(const std::string& key, const std::string& value_yaml) {
  Impl& s = *impl_;
  std::string origin = key + "=" + value_yaml;
  SourceLocation where{"--set " + origin, 0, 0};
  YAML::Node value;
  try {
    value = YAML::Load(value_yaml);
  } catch (const YAML::Exception& e) {
    throw InputError(where, key, "cannot read the value: " + e.msg);
  }
  if (!value.IsDefined() || value.IsNull()) value = YAML::Node(value_yaml);
  const YAML::Node params = s.root["params"];
  if (key.find('.') == std::string::npos) {
    if (params.IsMap() && params[key]) {
      double v;
      if (!value.IsScalar() || !parse_real(value.Scalar(), v))
        throw InputError(where, key, "scene parameter '" + key + "' takes a number, got '" + value_yaml + "'");
      s.param_overrides[key] = value.Scalar();
      return;
    }
    std::vector<std::string> candidates = kTopLevelKeys;
    if (params.IsMap())
      for (auto it = params.begin(); it != params.end(); ++it) candidates.push_back(it->first.Scalar());
    bool top_level = false;
    for (const auto& k : kTopLevelKeys) top_level |= k == key;
    if (!top_level) {
      std::string hint = closest_match(key, candidates);
      throw InputError(where, key,
                       "not a scene parameter nor a key" + (hint.empty() ? std::string() : " (did you mean '" + hint + "'?)"));
    }
  }
  std::vector<std::string> parts = split_dots(key);
  YAML::Node node = s.root;
  for (size_t i = 0; i + 1 < parts.size(); ++i) {
    const std::string& part = parts[i];
    if (part.empty()) throw InputError(where, key, "empty component in dotted key");
    if (node.IsSequence()) {
      long long index;
      if (!parse_int(part, index) || index < 0 || index >= static_cast<long long>(node.size()))
        throw InputError(where, key, "'" + part + "' is not an index of the list");
      node.reset(node[static_cast<size_t>(index)]);
      continue;
    }
    if (!node.IsMap() && !node.IsNull()) throw InputError(where, key, "'" + part + "' is inside a value, not a mapping");
    YAML::Node child = node[part];
    if (!child.IsDefined() || child.IsNull()) {
      node[part] = YAML::Node(YAML::NodeType::Map);
      child = node[part];
    }
    node.reset(child);
  }
  if (node.IsSequence()) {
    long long index;
    if (!parse_int(parts.back(), index) || index < 0 || index >= static_cast<long long>(node.size()))
      throw InputError(where, key, "'" + parts.back() + "' is not an index of the list");
    node[static_cast<size_t>(index)] = value;
  } else {
    // The key's parent already holds a value (`robot: segmented` and
    // `robot.segments=5`): yaml-cpp would throw BadSubscript.
    if (!node.IsMap() && !node.IsNull())
      throw InputError(where, key, "'" + parts[parts.size() - 2] + "' is a value, not a mapping: it has no key '" +
                                       parts.back() + "'");
    node[parts.back()] = value;
  }
  s.overrides[key] = origin;
}

ResolvedScene resolve_scene(const Scene& scene, const Registry& registry) {
  const Scene::Impl& s = scene.impl();
  Resolver r{s, registry, {}};
  ResolvedScene out;
  out.source_path = s.path;
  out.name = scene.name();
  const YAML::Node& root = s.root;

  for (auto it = root.begin(); it != root.end(); ++it) {
    std::string key = it->first.Scalar();
    bool known = false;
    for (const auto& k : kTopLevelKeys) known |= k == key;
    if (!known) {
      std::string hint = closest_match(key, kTopLevelKeys);
      r.fail(it->first, key, "unknown top-level key" + (hint.empty() ? std::string("; expected one of name, params, world, robot, gait, contacts, sensors") : " (did you mean '" + hint + "'?)"));
    }
  }

  // Scene parameters, in order: a parameter may use the ones before it.
  const YAML::Node params = root["params"];
  if (params && !params.IsNull()) {
    if (!params.IsMap()) r.fail(params, "params", "expected a mapping of parameter names to numbers");
    for (auto it = params.begin(); it != params.end(); ++it) {
      std::string name = it->first.Scalar();
      std::string key = "params." + name;
      auto ov = s.param_overrides.find(name);
      double v;
      if (ov != s.param_overrides.end()) {
        if (!parse_real(ov->second, v)) r.fail(it->second, key, "expected a number");
      } else {
        ParamDecl decl = required_real_param(name, "", "");
        v = r.real_value(it->second, key, decl);
      }
      r.params[name] = v;
    }
  }
  out.params = r.params;

  const YAML::Node world = root["world"];
  if (!world) r.fail(root, "world", "missing required section 'world' (dt_s, duration_s)");
  r.validate_mapping(world, "world", world_decls(), out.world);

  auto single = [&](const char* section, const char* kind) -> std::shared_ptr<ParamSet> {
    const YAML::Node node = root[section];
    if (!node || node.IsNull()) return nullptr;
    return r.plugin_set(node, section, kind, "");
  };
  out.robot = single("robot", kind::kRobot);
  out.gait = single("gait", kind::kGait);

  auto multiple = [&](const char* section, const char* kind, std::vector<std::shared_ptr<ParamSet>>& sets) {
    const YAML::Node node = root[section];
    if (!node || node.IsNull()) return;
    if (!node.IsMap())
      r.fail(node, section, std::string("expected a mapping: instance name -> ") + kind + " plugin parameters");
    for (auto it = node.begin(); it != node.end(); ++it) {
      std::string instance = it->first.Scalar();
      YAML::Node body = it->second;
      std::string path = std::string(section) + "." + instance;
      // `type:` defaults to the instance name.
      sets.push_back(r.plugin_set(body, path, kind, instance));
    }
  };
  multiple("contacts", kind::kContact, out.contacts);
  multiple("sensors", kind::kSensor, out.sensors);

  YAML::Emitter e;
  e.SetIndent(2);
  e << YAML::BeginMap;
  e << YAML::Key << "name" << YAML::Value << out.name;
  if (!out.params.empty()) {
    e << YAML::Key << "params" << YAML::Value << YAML::BeginMap;
    // Parameters in file order; their values are already substituted below.
    for (auto it = params.begin(); it != params.end(); ++it) {
      std::string name = it->first.Scalar();
      e << YAML::Key << name << YAML::Value << format_number(out.params[name]);
    }
    e << YAML::EndMap;
  }
  e << YAML::Key << "world" << YAML::Value;
  emit_set(e, out.world);
  if (out.robot) { e << YAML::Key << "robot" << YAML::Value; emit_set(e, *out.robot); }
  if (out.gait) { e << YAML::Key << "gait" << YAML::Value; emit_set(e, *out.gait); }
  auto emit_section = [&](const char* section, const std::vector<std::shared_ptr<ParamSet>>& sets) {
    if (sets.empty()) return;
    e << YAML::Key << section << YAML::Value << YAML::BeginMap;
    for (const auto& set : sets) {
      e << YAML::Key << set->path.substr(std::string(section).size() + 1) << YAML::Value;
      emit_set(e, *set);
    }
    e << YAML::EndMap;
  };
  emit_section("contacts", out.contacts);
  emit_section("sensors", out.sensors);
  e << YAML::EndMap;
  out.resolved_yaml = std::string(e.c_str()) + "\n";
  return out;
}

namespace {
void collect_paths(const ParamSet& set, const std::vector<ParamDecl>& decls, const Registry& registry,
                   std::vector<ScenePath>& out) {
  for (const auto& d : decls) {
    if (!set.has(d.name)) continue;
    std::string key = join_key(set.path, d.name);
    if (d.type == ParamType::String && d.path_use != PathUse::None) {
      const std::string& v = set.string(d.name);
      const bool is_default = d.default_value && std::holds_alternative<std::string>(*d.default_value) &&
                              std::get<std::string>(*d.default_value) == v;
      if (!v.empty()) out.push_back({key, v, d.path_use, is_default});
    } else if (d.type == ParamType::Record) {
      collect_paths(set.record(d.name), d.children, registry, out);
    } else if (d.type == ParamType::RecordList) {
      for (const auto& r : set.records(d.name)) collect_paths(*r, d.children, registry, out);
    } else if (d.type == ParamType::Plugin) {
      const ParamSet& nested = set.plugin(d.name);
      if (const PluginInfo* info = registry.find(d.plugin_kind, nested.type_name))
        collect_paths(nested, info->params, registry, out);
    }
  }
}
}  // namespace

std::vector<ScenePath> scene_paths(const ResolvedScene& scene, const Registry& registry) {
  std::vector<ScenePath> out;
  auto plugin = [&](const std::shared_ptr<ParamSet>& set, const char* kind) {
    if (!set) return;
    if (const PluginInfo* info = registry.find(kind, set->type_name)) collect_paths(*set, info->params, registry, out);
  };
  plugin(scene.robot, kind::kRobot);
  plugin(scene.gait, kind::kGait);
  for (const auto& c : scene.contacts) plugin(c, kind::kContact);
  for (const auto& s : scene.sensors) plugin(s, kind::kSensor);
  return out;
}

std::string Scene::get(const std::string& key, const Registry& registry) const {
  ResolvedScene r = resolve_scene(*this, registry);
  auto p = r.params.find(key);
  if (p != r.params.end()) return format_number(p->second);
  YAML::Node node = YAML::Load(r.resolved_yaml);
  for (const auto& part : split_dots(key)) {
    if (node.IsSequence()) {
      long long index;
      if (!parse_int(part, index) || index < 0 || index >= static_cast<long long>(node.size()))
        throw InputError(SourceLocation{impl_->path, 0, 0}, key, "no such key");
      node.reset(node[static_cast<size_t>(index)]);
    } else if (node.IsMap() && node[part]) {
      node.reset(node[part]);
    } else {
      throw InputError(SourceLocation{impl_->path, 0, 0}, key, "no such key");
    }
  }
  if (node.IsScalar()) return node.Scalar();
  YAML::Emitter e;
  e << YAML::Flow << node;
  return e.c_str();
}

std::vector<ParamDecl> world_param_decls() { return world_decls(); }

}  // namespace scincus
