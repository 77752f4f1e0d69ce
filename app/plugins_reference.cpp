// The plugin reference (plugins_reference.h): a terminal-width text listing,
// Markdown tables in the plugin READMEs' layout, or JSON for tools.
#include "plugins_reference.h"

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "scincus/number_text.h"
#include "scincus/scene.h"
#include "scincus/version.h"

namespace scincus::app {

namespace {

std::string number_text(double v) { return shortest_number_text(v); }

std::string default_text(const ParamDecl& d) {
  if (!d.default_value) {
    if (d.type == ParamType::Plugin) return d.default_plugin.empty() ? "(required)" : d.default_plugin;
    if (d.type == ParamType::Record) return "";
    return d.optional ? "(optional)" : "(required)";
  }
  const Value& v = *d.default_value;
  if (auto x = std::get_if<double>(&v)) return number_text(*x);
  if (auto x = std::get_if<long long>(&v)) return std::to_string(*x);
  if (auto x = std::get_if<bool>(&v)) return *x ? "true" : "false";
  if (auto x = std::get_if<std::string>(&v)) return x->empty() ? "\"\"" : *x;
  if (auto x = std::get_if<Vec3>(&v))
    return "[" + number_text(x->x()) + ", " + number_text(x->y()) + ", " + number_text(x->z()) + "]";
  if (auto x = std::get_if<std::vector<double>>(&v)) {
    std::string s = "[";
    for (size_t i = 0; i < x->size(); ++i) s += (i ? ", " : "") + number_text((*x)[i]);
    return s + "]";
  }
  return "[]";
}

std::string range_text(const ParamDecl& d) {
  if (d.type == ParamType::Choice) {
    std::string s;
    for (const auto& c : d.choices) s += (s.empty() ? "" : ", ") + c;
    return s;
  }
  if (d.type == ParamType::Plugin) return "kind " + d.plugin_kind;
  if (std::isinf(d.min) && std::isinf(d.max)) return "";
  const std::string lo = std::isinf(d.min) ? "" : number_text(d.min);
  const std::string hi = std::isinf(d.max) ? "" : number_text(d.max);
  if (d.min_exclusive) return "(" + lo + ", " + (hi.empty() ? "inf)" : hi + "]");
  if (hi.empty()) return ">= " + lo;
  if (lo.empty()) return "<= " + hi;
  return lo + ".." + hi;
}

// ---- text: one line a parameter, its doc wrapped to 120 columns below it

void print_wrapped(const std::string& text, int indent) {
  const size_t width = 120 - static_cast<size_t>(indent);
  std::string line;
  auto flush = [&] {
    if (!line.empty()) std::printf("%*s%s\n", indent, "", line.c_str());
    line.clear();
  };
  size_t start = 0;
  while (start < text.size()) {
    size_t end = text.find(' ', start);
    if (end == std::string::npos) end = text.size();
    const std::string word = text.substr(start, end - start);
    if (!line.empty() && line.size() + 1 + word.size() > width) flush();
    line += (line.empty() ? "" : " ") + word;
    start = end + 1;
  }
  flush();
}

void print_text_decls(const std::vector<ParamDecl>& decls, int indent) {
  for (const auto& d : decls) {
    std::string facts = param_type_name(d.type);
    if (!d.unit.empty()) facts += ", " + d.unit;
    const std::string def = default_text(d), range = range_text(d);
    if (!def.empty()) facts += ", default " + def;
    if (!range.empty()) facts += ", " + range;
    print_wrapped(d.name + "  (" + facts + ")", indent);
    print_wrapped(d.doc, indent + 4);
    if (!d.children.empty()) print_text_decls(d.children, indent + 2);
  }
}

// ---- Markdown: the READMEs' table

std::string cell(std::string s) {
  for (size_t i = 0; (i = s.find('|', i)) != std::string::npos; i += 2) s.replace(i, 1, "\\|");
  return s;
}

void print_markdown_rows(const std::vector<ParamDecl>& decls, const std::string& prefix) {
  for (const auto& d : decls) {
    std::printf("| %s%s | %s | %s | %s | %s |\n", prefix.c_str(), d.name.c_str(), cell(d.unit).c_str(),
                cell(default_text(d)).c_str(), cell(range_text(d)).c_str(), cell(d.doc).c_str());
    if (!d.children.empty()) print_markdown_rows(d.children, prefix + d.name + ".");
  }
}

void print_markdown_table(const std::vector<ParamDecl>& decls) {
  std::printf("| parameter | unit | default | range | meaning |\n| --- | --- | --- | --- | --- |\n");
  print_markdown_rows(decls, "");
}

// ---- JSON

nlohmann::ordered_json decls_json(const std::vector<ParamDecl>& decls) {
  nlohmann::ordered_json list = nlohmann::ordered_json::array();
  for (const auto& d : decls) {
    nlohmann::ordered_json p;
    p["name"] = d.name;
    p["type"] = param_type_name(d.type);
    p["unit"] = d.unit;
    p["doc"] = d.doc;
    if (d.default_value) p["default"] = default_text(d);
    else p["default"] = nullptr;
    p["required"] = !d.default_value && !d.optional && d.type != ParamType::Record &&
                    !(d.type == ParamType::Plugin && !d.default_plugin.empty());
    if (!std::isinf(d.min)) p["min"] = d.min;
    if (!std::isinf(d.max)) p["max"] = d.max;
    if (d.min_exclusive) p["min_exclusive"] = true;
    if (!d.choices.empty()) p["choices"] = d.choices;
    if (!d.plugin_kind.empty()) p["plugin_kind"] = d.plugin_kind;
    if (!d.children.empty()) p["children"] = decls_json(d.children);
    list.push_back(std::move(p));
  }
  return list;
}

bool matches(const PluginInfo& p, const std::string& filter) {
  return filter.empty() || filter == p.name || filter == p.kind || filter == p.kind + "/" + p.name;
}

}  // namespace

int print_plugins_reference(const Registry& registry, const std::string& filter, ReferenceFormat format) {
  std::vector<const PluginInfo*> chosen;
  for (const auto* p : registry.all())
    if (matches(*p, filter)) chosen.push_back(p);
  const bool show_world = filter.empty() || filter == "world";
  if (chosen.empty() && !show_world) {
    std::fprintf(stderr, "scincus plugins: no plugin or kind named '%s' (scincus plugins lists them all)\n",
                 filter.c_str());
    return 2;
  }
  const std::vector<ParamDecl> world = world_param_decls();
  switch (format) {
    case ReferenceFormat::Json: {
      nlohmann::ordered_json doc;
      doc["scincus_version"] = kVersionString;
      doc["sdk_version"] = kSdkVersion;
      if (show_world) doc["world"] = decls_json(world);
      doc["plugins"] = nlohmann::ordered_json::array();
      for (const auto* p : chosen)
        doc["plugins"].push_back({{"kind", p->kind}, {"name", p->name}, {"version", p->version},
                                  {"doc", p->doc}, {"library", p->library}, {"params", decls_json(p->params)}});
      std::printf("%s\n", doc.dump(2).c_str());
      return 0;
    }
    case ReferenceFormat::Markdown:
      if (show_world) {
        std::printf("## world\n\nThe scene's `world:` section.\n\n");
        print_markdown_table(world);
      }
      for (const auto* p : chosen) {
        std::printf("\n## %s/%s\n\n%s\n\n", p->kind.c_str(), p->name.c_str(), p->doc.c_str());
        if (p->params.empty()) std::printf("No parameters.\n");
        else print_markdown_table(p->params);
      }
      return 0;
    case ReferenceFormat::Text:
      std::printf("Scincus %s, SDK version %d\n", kVersionString, kSdkVersion);
      if (show_world) {
        std::printf("\nworld:\n  the scene's world section\n");
        print_text_decls(world, 4);
      }
      for (const auto* p : chosen) {
        std::printf("\n%s/%s  (version %s)\n", p->kind.c_str(), p->name.c_str(), p->version.c_str());
        print_wrapped(p->doc, 2);
        print_text_decls(p->params, 4);
      }
      return 0;
  }
  return 0;
}

}  // namespace scincus::app
