#include "uavtb/scenarios/config/overrides.h"

#include <yaml-cpp/yaml.h>

#include <cctype>

namespace uavtb::scenarios {
namespace {

struct Step {
  std::string key;       // a mapping key (empty for a selector)
  std::string selector;  // what was in [...] (empty for a key)
};

StatusOr<std::vector<Step>> Split(const std::string& key) {
  std::vector<Step> steps;
  size_t i = 0;
  while (i < key.size()) {
    if (key[i] == '.') {
      if (i == 0 || i + 1 == key.size() || key[i + 1] == '.' || key[i + 1] == '[') {
        return Status::Error("misplaced '.'");
      }
      ++i;
      continue;
    }
    if (key[i] == '[') {
      const size_t close = key.find(']', i);
      if (close == std::string::npos || close == i + 1)
        return Status::Error("unclosed or empty []");
      if (steps.empty()) return Status::Error("[...] must follow a key");
      steps.push_back({"", key.substr(i + 1, close - i - 1)});
      i = close + 1;
      continue;
    }
    size_t end = i;
    while (end < key.size() && key[end] != '.' && key[end] != '[') ++end;
    steps.push_back({key.substr(i, end - i), ""});
    i = end;
  }
  if (steps.empty()) return Status::Error("empty key");
  return steps;
}

bool IsIndex(const std::string& s) {
  if (s.empty()) return false;
  for (char c : s) {
    if (!std::isdigit(static_cast<unsigned char>(c))) return false;
  }
  return true;
}

std::string Scalar(const YAML::Node& n, const char* key) {
  const YAML::Node v = n.IsMap() ? n[key] : YAML::Node();
  return v && v.IsScalar() ? v.as<std::string>() : std::string();
}

// The entry of `list` that `selector` names (by index, name, vehicle/name or type).
StatusOr<YAML::Node> Select(YAML::Node list, const std::string& selector, const std::string& at) {
  if (!list.IsSequence()) return Status::Error(at + " is not a list");
  if (IsIndex(selector)) {
    const size_t k = std::stoul(selector);
    if (k >= list.size()) {
      return Status::Error(at + " has " + std::to_string(list.size()) + " entries, no [" +
                           selector + "]");
    }
    return list[k];
  }
  if (selector[0] == '+') {
    YAML::Node entry(YAML::NodeType::Map);
    entry["type"] = selector.substr(1);
    list.push_back(entry);
    return list[list.size() - 1];
  }
  std::vector<YAML::Node> matches;
  for (size_t k = 0; k < list.size(); ++k) {
    const YAML::Node e = list[k];
    const std::string name = Scalar(e, "name"), vehicle = Scalar(e, "vehicle");
    const bool hit = name == selector || (!vehicle.empty() && vehicle + "/" + name == selector) ||
                     (name.empty() && Scalar(e, "type") == selector);
    if (hit) matches.push_back(e);
  }
  if (matches.empty()) return Status::Error(at + " has no entry '" + selector + "'");
  if (matches.size() > 1) {
    return Status::Error(at + " has " + std::to_string(matches.size()) + " entries '" + selector +
                         "' (name one by index or as <vehicle>/<name>)");
  }
  return matches.front();
}

}  // namespace

StatusOr<ScenarioOverride> ParseOverride(const std::string& text) {
  const size_t eq = text.find('=');
  if (eq == std::string::npos) {
    return Status::Error("--set " + text + ": expected KEY=VALUE (e.g. navigation.model=truth)");
  }
  if (eq == 0) return Status::Error("--set " + text + ": the key is empty");
  return ScenarioOverride{text.substr(0, eq), text.substr(eq + 1)};
}

Status ApplyOverride(YAML::Node& root, const ScenarioOverride& o) {
  const std::string where = "--set " + o.key + "=" + o.value + ": ";
  StatusOr<std::vector<Step>> steps = Split(o.key);
  if (!steps.ok()) return Status::Error(where + "bad key (" + steps.status().message() + ")");
  YAML::Node value;
  try {
    value = YAML::Load(o.value);
  } catch (const YAML::Exception& e) {
    return Status::Error(where + "the value is not YAML (" + e.msg + ")");
  }
  YAML::Node cur = root;
  std::string at;
  for (size_t i = 0; i < steps->size(); ++i) {
    const Step& st = (*steps)[i];
    const bool last = i + 1 == steps->size();
    if (!st.key.empty()) {
      at += (at.empty() ? "" : ".") + st.key;
      if (!cur.IsMap()) return Status::Error(where + "'" + at + "': its parent is not a mapping");
      if (last) {
        cur[st.key] = value;
        return Status::Ok();
      }
      YAML::Node next = cur[st.key];
      if (!next || next.IsNull()) {
        const bool list_next = !(*steps)[i + 1].selector.empty();
        cur[st.key] = YAML::Node(list_next ? YAML::NodeType::Sequence : YAML::NodeType::Map);
        next = cur[st.key];
      }
      cur.reset(next);
      continue;
    }
    StatusOr<YAML::Node> entry = Select(cur, st.selector, "'" + at + "'");
    if (!entry.ok()) return Status::Error(where + entry.status().message());
    at += "[" + st.selector + "]";
    if (last) {
      YAML::Node e = entry.value();
      e = value;
      return Status::Ok();
    }
    cur.reset(entry.value());
  }
  return Status::Ok();
}

std::string DescribeOverrides(const std::vector<ScenarioOverride>& overrides) {
  std::string s;
  for (const auto& o : overrides) s += (s.empty() ? "--set " : " --set ") + o.key + "=" + o.value;
  return s;
}

}  // namespace uavtb::scenarios
