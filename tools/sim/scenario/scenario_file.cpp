#include "tools/sim/scenario/scenario_file.hpp"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "tools/sim/scenario/scenario_error.hpp"
#include "tools/sim/scenario/scenario_yaml.hpp"

namespace lrodom::sim {
namespace {

namespace fs = std::filesystem;

bool is_path(const std::string& name) {
  return name.find('/') != std::string::npos || (name.size() > 5 && name.ends_with(".yaml"));
}

std::string builtin_list() {
  std::string s;
  for (const std::string& name : builtin_scenario_names()) s += (s.empty() ? "" : ", ") + name;
  return s.empty() ? "none in " + scenario_dir() : s;
}

YAML::Node parse_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw ScenarioError(path + ": cannot be read");
  std::stringstream text;
  text << in.rdbuf();
  try {
    YAML::Node doc = YAML::Load(text.str());
    if (doc.IsNull()) doc = YAML::Node(YAML::NodeType::Map);
    if (!doc.IsMap()) throw ScenarioError(path + ": the document is not a map of keys");
    return doc;
  } catch (const YAML::Exception& e) {
    throw ScenarioError(path + ":" + std::to_string(e.mark.line + 1) + ":" +
                        std::to_string(e.mark.column + 1) + ": " + e.msg);
  }
}

// Copies `child` over `base`: maps merge key by key, everything else is replaced.
void merge_into(YAML::Node base, const YAML::Node& child) {
  for (const auto& entry : child) {
    const std::string key = entry.first.as<std::string>();
    const YAML::Node& cbase = base;
    const YAML::Node existing = cbase[key];
    if (existing && existing.IsMap() && entry.second.IsMap()) {
      merge_into(base[key], entry.second);
    } else {
      base[key] = YAML::Clone(entry.second);
    }
  }
}

YAML::Node load_chain(const std::string& path, std::vector<std::string>& chain) {
  const std::string canonical = fs::weakly_canonical(path).string();
  if (std::find(chain.begin(), chain.end(), canonical) != chain.end()) {
    std::string cycle;
    for (const std::string& p : chain) cycle += fs::path(p).filename().string() + " -> ";
    throw ScenarioError(chain.back() + ": base: " + fs::path(path).filename().string() +
                        " makes a cycle (" + cycle + fs::path(path).filename().string() + ")");
  }
  chain.push_back(canonical);
  YAML::Node doc = parse_file(path);
  const YAML::Node& cdoc = doc;
  const YAML::Node base_node = cdoc["base"];
  if (!base_node) return doc;

  if (!base_node.IsScalar() || base_node.Scalar().empty()) {
    throw ScenarioError(path + ": base: " + yaml_text(base_node) +
                        " is not allowed (the name of a scenario in the same directory, or a "
                        "path to a .yaml file relative to this one)");
  }
  const std::string name = base_node.Scalar();
  const fs::path dir = fs::path(path).parent_path();
  const fs::path base_path = is_path(name) ? dir / name : dir / (name + ".yaml");
  if (!fs::is_regular_file(base_path)) {
    throw ScenarioError(path + ": base: " + name + " is not allowed (no scenario file " +
                        base_path.string() + ")");
  }
  YAML::Node merged = load_chain(base_path.string(), chain);
  doc.remove("base");
  merge_into(merged, doc);
  return merged;
}

}  // namespace

std::string scenario_dir() {
  const char* env = std::getenv("LRODOM_SCENARIO_DIR");
  return env != nullptr && *env != '\0' ? std::string(env) : std::string(LRODOM_SCENARIO_DIR);
}

std::string resolve_scenario_path(const std::string& name_or_path) {
  const std::string path =
      is_path(name_or_path) ? name_or_path : scenario_dir() + "/" + name_or_path + ".yaml";
  if (!fs::is_regular_file(path)) {
    throw ScenarioError(name_or_path + ": no such scenario file (" + path +
                        "); built-in scenarios: " + builtin_list());
  }
  return path;
}

std::vector<std::string> builtin_scenario_names() {
  std::vector<std::string> names;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(scenario_dir(), ec)) {
    if (entry.is_regular_file() && entry.path().extension() == ".yaml") {
      names.push_back(entry.path().stem().string());
    }
  }
  std::sort(names.begin(), names.end());
  return names;
}

YAML::Node load_merged_document(const std::string& path) {
  std::vector<std::string> chain;
  return load_chain(path, chain);
}

}  // namespace lrodom::sim
