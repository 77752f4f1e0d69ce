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
  if (d.min_exclusive) return hi.empty() ? "> " + lo : "(" + lo + ", " + hi + "]";
  if (hi.empty()) return ">= " + lo;
  if (lo.empty()) return "<= " + hi;
  return lo + ".." + hi;
}

// ---- text: one line a parameter, its doc wrapped to 120 columns below it

// Continuation lines hang 4 columns further in.
void print_wrapped(const std::string& text, int indent) {
  std::string line;
  int line_indent = indent;
  auto flush = [&] {
    if (!line.empty()) std::printf("%*s%s\n", line_indent, "", line.c_str());
    line.clear();
    line_indent = indent + 4;
  };
  size_t start = 0;
  while (start < text.size()) {
    size_t end = text.find(' ', start);
    if (end == std::string::npos) end = text.size();
    const std::string word = text.substr(start, end - start);
    if (!line.empty() && line.size() + 1 + word.size() > 120 - static_cast<size_t>(line_indent)) flush();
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

// Where an output goes, in one word: "series", "summary", "file".
std::string output_place(OutputKind kind) {
  return kind == OutputKind::SeriesColumn ? "series" : kind == OutputKind::SummaryKey ? "summary" : "file";
}

void print_text_outputs(const std::vector<OutputDecl>& outputs, int indent) {
  for (const auto& o : outputs)
    print_wrapped(output_place(o.kind) + " " + o.name + (o.unit.empty() ? "" : "  (" + o.unit + ")") + ": " + o.doc,
                  indent);
}

// ---- Markdown: the READMEs' table

std::string cell(std::string s) {
  for (size_t i = 0; (i = s.find('|', i)) != std::string::npos; i += 2) s.replace(i, 1, "\\|");
  return s;
}

void append_markdown_rows(std::string& out, const std::vector<ParamDecl>& decls, const std::string& prefix) {
  for (const auto& d : decls) {
    out += "| " + prefix + d.name + " | " + cell(d.unit) + " | " + cell(default_text(d)) + " | " +
           cell(range_text(d)) + " | " + cell(d.doc) + " |\n";
    if (!d.children.empty()) append_markdown_rows(out, d.children, prefix + d.name + ".");
  }
}

std::string markdown_params_table(const std::vector<ParamDecl>& decls) {
  if (decls.empty()) return "No parameters.\n";
  std::string out = "| parameter | unit | default | range | meaning |\n| --- | --- | --- | --- | --- |\n";
  append_markdown_rows(out, decls, "");
  return out;
}

// Names go in code spans: "<j>" would otherwise read as an HTML tag.
std::string markdown_outputs_table(const std::vector<OutputDecl>& outputs) {
  std::string out = "| output | unit | meaning |\n| --- | --- | --- |\n";
  for (const auto& o : outputs)
    out += "| " + output_place(o.kind) + " `" + cell(o.name) + "` | " + cell(o.unit) + " | " + cell(o.doc) + " |\n";
  return out;
}

// ---- JSON

nlohmann::ordered_json outputs_json(const std::vector<OutputDecl>& outputs) {
  nlohmann::ordered_json list = nlohmann::ordered_json::array();
  for (const auto& o : outputs)
    list.push_back({{"kind", output_kind_name(o.kind)}, {"name", o.name}, {"unit", o.unit}, {"doc", o.doc}});
  return list;
}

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

std::string plugin_readme_block(const PluginInfo& info) {
  std::string out = readme_block_begin(info) + "\n\n## Parameters\n\n" + markdown_params_table(info.params);
  if (!info.outputs.empty()) out += "\n## Outputs\n\n" + markdown_outputs_table(info.outputs);
  return out + "\n" + kReadmeBlockEnd + "\n";
}

std::string readme_block_begin(const PluginInfo& info) {
  return "<!-- generated by `scincus plugins " + info.kind + "/" + info.name +
         " --readme`: edit the plugin's declarations, then run scripts/update_readmes.py -->";
}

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
      if (show_world) {
        doc["world"] = decls_json(world);
        doc["run_outputs"] = outputs_json(kernel_output_decls());
      }
      doc["plugins"] = nlohmann::ordered_json::array();
      for (const auto* p : chosen)
        doc["plugins"].push_back({{"kind", p->kind}, {"name", p->name}, {"version", p->version},
                                  {"doc", p->doc}, {"library", p->library}, {"params", decls_json(p->params)},
                                  {"outputs", outputs_json(p->outputs)}});
      std::printf("%s\n", doc.dump(2).c_str());
      return 0;
    }
    case ReferenceFormat::Markdown:
      if (show_world) {
        std::printf("## world\n\nThe scene's `world:` section.\n\n%s", markdown_params_table(world).c_str());
        std::printf("\n## run\n\nWhat every run writes, whatever its plugins.\n\n%s",
                    markdown_outputs_table(kernel_output_decls()).c_str());
      }
      for (const auto* p : chosen) {
        std::printf("\n## %s/%s\n\n%s\n\n%s", p->kind.c_str(), p->name.c_str(), p->doc.c_str(),
                    markdown_params_table(p->params).c_str());
        if (!p->outputs.empty()) std::printf("\n%s", markdown_outputs_table(p->outputs).c_str());
      }
      return 0;
    case ReferenceFormat::Readme:
      if (chosen.size() != 1) {
        std::fprintf(stderr, "scincus plugins --readme: name one plugin (KIND/NAME); '%s' matches %zu\n",
                     filter.c_str(), chosen.size());
        return 2;
      }
      std::printf("%s", plugin_readme_block(*chosen.front()).c_str());
      return 0;
    case ReferenceFormat::Text:
      std::printf("Scincus %s, SDK version %d\n", kVersionString, kSdkVersion);
      if (show_world) {
        std::printf("\nworld:\n  the scene's world section\n");
        print_text_decls(world, 4);
        std::printf("\nrun:\n  what every run writes\n");
        print_text_outputs(kernel_output_decls(), 4);
      }
      for (const auto* p : chosen) {
        std::printf("\n%s/%s  (version %s)\n", p->kind.c_str(), p->name.c_str(), p->version.c_str());
        print_wrapped(p->doc, 2);
        print_text_decls(p->params, 4);
        if (!p->outputs.empty()) {
          std::printf("  writes:\n");
          print_text_outputs(p->outputs, 4);
        }
      }
      return 0;
  }
  return 0;
}

}  // namespace scincus::app
