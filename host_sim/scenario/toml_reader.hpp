// Typed, position-aware reads from a toml++ table. Every read records the key it looked at;
// check_unknown() then rejects every key nobody read (typos are errors). Errors are
// ScenarioError, whose message names the file, line, column and dotted key.
#pragma once
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include <toml++/toml.h>

#include "common/math/types.hpp"

namespace adcs::sim {

class ScenarioError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// "file:line:col: key 'k': message" (file/line from the node's source region).
[[noreturn]] void throw_at(const toml::node* node, const std::string& fallback_file,
                           const std::string& key, const std::string& message);

class TomlReader {
 public:
  TomlReader(const toml::table& root, std::string file) : root_(root), file_(std::move(file)) {}

  bool has(const std::string& key);
  double number(const std::string& key, double fallback);
  double positive(const std::string& key, double fallback);  //!< > 0
  int integer(const std::string& key, int fallback);
  bool boolean(const std::string& key, bool fallback);
  std::string string(const std::string& key, const std::string& fallback);
  /// Exactly n numbers.
  std::vector<double> numbers(const std::string& key, std::size_t n, const std::vector<double>& fallback);
  math::Vec3d vec3(const std::string& key, const math::Vec3d& fallback);
  std::vector<std::string> strings(const std::string& key, const std::vector<std::string>& fallback);
  /// Marks a whole subtree as known (e.g. a table the reader passes on elsewhere).
  void accept_subtree(const std::string& key) { subtrees_.insert(key); }

  /// Throws ScenarioError for every key (leaf or table) no read touched.
  void check_unknown() const;
  /// Error at a key that exists.
  [[noreturn]] void fail(const std::string& key, const std::string& message) const;
  const std::string& file() const { return file_; }

 private:
  const toml::node* find(const std::string& key);
  void walk(const toml::table& t, const std::string& prefix, std::vector<std::string>& bad) const;

  const toml::table& root_;
  std::string file_;
  std::set<std::string> used_;
  std::set<std::string> subtrees_;
};

/// Sets root[dotted.key] = value, parsing value as TOML ("[10,10,10]", "3.5", "\"text\"",
/// "true"); creates missing tables. Errors name the --set argument.
void apply_override(toml::table& root, const std::string& assignment);
/// Sets root[dotted.key] = node (creating tables).
void set_path(toml::table& root, const std::string& key, toml::node&& node, const std::string& origin);

}  // namespace adcs::sim
