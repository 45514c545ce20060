#include "host_sim/scenario/toml_reader.hpp"

#include <sstream>

namespace adcs::sim {

void throw_at(const toml::node* node, const std::string& fallback_file, const std::string& key,
              const std::string& message) {
  std::ostringstream os;
  std::string file = fallback_file;
  if (node != nullptr && node->source().path) {
    file = *node->source().path;
  }
  os << file;
  if (node != nullptr && node->source().begin.line > 0) {
    os << ':' << node->source().begin.line << ':' << node->source().begin.column;
  }
  os << ": key '" << key << "': " << message;
  throw ScenarioError(os.str());
}

const toml::node* TomlReader::find(const std::string& key) {
  used_.insert(key);
  return root_.at_path(key).node();
}

bool TomlReader::has(const std::string& key) { return find(key) != nullptr; }

void TomlReader::fail(const std::string& key, const std::string& message) const {
  throw_at(root_.at_path(key).node(), file_, key, message);
}

double TomlReader::number(const std::string& key, double fallback) {
  const toml::node* n = find(key);
  if (n == nullptr) return fallback;
  if (!n->is_number()) fail(key, "expected a number");
  return n->value<double>().value_or(fallback);
}

double TomlReader::positive(const std::string& key, double fallback) {
  const double v = number(key, fallback);
  if (!(v > 0.0)) fail(key, "must be > 0");
  return v;
}

int TomlReader::integer(const std::string& key, int fallback) {
  const toml::node* n = find(key);
  if (n == nullptr) return fallback;
  if (!n->is_integer()) fail(key, "expected an integer");
  return static_cast<int>(n->value<std::int64_t>().value_or(fallback));
}

bool TomlReader::boolean(const std::string& key, bool fallback) {
  const toml::node* n = find(key);
  if (n == nullptr) return fallback;
  if (!n->is_boolean()) fail(key, "expected true or false");
  return n->value<bool>().value_or(fallback);
}

std::string TomlReader::string(const std::string& key, const std::string& fallback) {
  const toml::node* n = find(key);
  if (n == nullptr) return fallback;
  if (!n->is_string()) fail(key, "expected a string");
  return n->value<std::string>().value_or(fallback);
}

std::vector<double> TomlReader::numbers(const std::string& key, std::size_t count,
                                        const std::vector<double>& fallback) {
  const toml::node* n = find(key);
  if (n == nullptr) return fallback;
  const toml::array* a = n->as_array();
  if (a == nullptr || a->size() != count) {
    fail(key, "expected an array of " + std::to_string(count) + " numbers");
  }
  std::vector<double> out;
  for (const toml::node& e : *a) {
    if (!e.is_number()) fail(key, "expected an array of " + std::to_string(count) + " numbers");
    out.push_back(e.value<double>().value_or(0.0));
  }
  return out;
}

math::Vec3d TomlReader::vec3(const std::string& key, const math::Vec3d& fallback) {
  const std::vector<double> v = numbers(key, 3, {fallback.x(), fallback.y(), fallback.z()});
  return {v[0], v[1], v[2]};
}

std::vector<std::string> TomlReader::strings(const std::string& key,
                                             const std::vector<std::string>& fallback) {
  const toml::node* n = find(key);
  if (n == nullptr) return fallback;
  const toml::array* a = n->as_array();
  if (a == nullptr) fail(key, "expected an array of strings");
  std::vector<std::string> out;
  for (const toml::node& e : *a) {
    if (!e.is_string()) fail(key, "expected an array of strings");
    out.push_back(e.value<std::string>().value_or(""));
  }
  return out;
}

void TomlReader::walk(const toml::table& t, const std::string& prefix,
                      std::vector<std::string>& bad) const {
  for (const auto& [k, node] : t) {
    const std::string key = prefix.empty() ? std::string(k.str()) : prefix + "." + std::string(k.str());
    if (used_.count(key) != 0 || subtrees_.count(key) != 0) {
      continue;
    }
    if (const toml::table* sub = node.as_table()) {
      walk(*sub, key, bad);
      continue;
    }
    if (const toml::array* arr = node.as_array(); arr != nullptr && arr->is_array_of_tables()) {
      for (std::size_t i = 0; i < arr->size(); ++i) {
        walk(*arr->get(i)->as_table(), key + "[" + std::to_string(i) + "]", bad);
      }
      continue;
    }
    std::ostringstream os;
    const std::string file = node.source().path ? *node.source().path : file_;
    os << file;
    if (node.source().begin.line > 0) os << ':' << node.source().begin.line << ':' << node.source().begin.column;
    os << ": key '" << key << "': unknown key";
    bad.push_back(os.str());
  }
}

void TomlReader::check_unknown() const {
  std::vector<std::string> bad;
  walk(root_, "", bad);
  if (bad.empty()) return;
  std::string msg;
  for (const std::string& b : bad) msg += (msg.empty() ? "" : "\n") + b;
  throw ScenarioError(msg);
}

void set_path(toml::table& root, const std::string& key, toml::node&& node, const std::string& origin) {
  toml::table* t = &root;
  std::size_t start = 0;
  for (;;) {
    const std::size_t dot = key.find('.', start);
    const std::string part = key.substr(start, dot == std::string::npos ? std::string::npos : dot - start);
    if (part.empty()) throw ScenarioError(origin + ": key '" + key + "': empty key component");
    if (dot == std::string::npos) {
      t->insert_or_assign(part, std::move(node));
      return;
    }
    toml::node* child = t->get(part);
    if (child == nullptr) {
      t->insert_or_assign(part, toml::table{});
      child = t->get(part);
    }
    if (!child->is_table()) {
      throw ScenarioError(origin + ": key '" + key + "': '" + part + "' is not a table");
    }
    t = child->as_table();
    start = dot + 1;
  }
}

void apply_override(toml::table& root, const std::string& assignment) {
  const std::size_t eq = assignment.find('=');
  const std::string origin = "--set " + assignment;
  if (eq == std::string::npos || eq == 0) {
    throw ScenarioError(origin + ": expected path.key=value");
  }
  const std::string key = assignment.substr(0, eq);
  const std::string value = assignment.substr(eq + 1);
  toml::table parsed;
  try {
    parsed = toml::parse("v = " + value, std::string_view("--set " + key));
  } catch (const toml::parse_error& e) {
    throw ScenarioError(origin + ": key '" + key + "': value is not TOML (" +
                        std::string(e.description()) + "); strings need quotes: key='\"text\"'");
  }
  toml::node* v = parsed.get("v");
  if (v == nullptr) throw ScenarioError(origin + ": no value");
  // move the node out of the temporary table keeping its source region ("--set key")
  if (v->is_table()) {
    set_path(root, key, std::move(*v->as_table()), origin);
  } else if (v->is_array()) {
    set_path(root, key, std::move(*v->as_array()), origin);
  } else {
    v->visit([&](auto&& n) {
      using N = std::decay_t<decltype(n)>;
      if constexpr (toml::is_value<N>) {
        set_path(root, key, std::move(n), origin);  // a move keeps the source region
      }
    });
  }
}

}  // namespace adcs::sim
