#include "ground/dict_lookup.hpp"

#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "ground/dictionary_text_gen.hpp"
#include "ground/errors.hpp"

namespace adcs::ground {

std::string lower(std::string s) {
  for (char& c : s) {
    c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  }
  return s;
}

NodeRef resolve_node(const std::string& text, std::uint16_t max_address) {
  for (const dict::NodeSpec& n : dict::kNodes) {
    if (lower(text) == n.name) {
      return {n.name, n.address, n.mask != 0u ? n.mask : dict::kAnyNode};
    }
  }
  char* end = nullptr;
  errno = 0;
  const long a = std::strtol(text.c_str(), &end, 0);
  if (text.empty() || *end != '\0' || errno != 0 || a < 0 || a > max_address) {
    std::string names;
    for (const dict::NodeSpec& n : dict::kNodes) {
      names += std::string(names.empty() ? "" : ", ") + n.name;
    }
    throw UsageError("unknown node '" + text + "' (dictionary nodes: " + names +
                     ", or a CSP address 0.." + std::to_string(max_address) + ")");
  }
  NodeRef r{"node" + std::to_string(a), static_cast<std::uint16_t>(a), dict::kAnyNode};
  for (const dict::NodeSpec& n : dict::kNodes) {
    if (n.address == a) {
      r.name = n.name;
      r.mask = n.mask != 0u ? n.mask : dict::kAnyNode;
    }
  }
  return r;
}

const dict::CommandSpec& find_command(const std::string& name) {
  for (const dict::CommandSpec& c : dict::kCommands) {
    if (lower(name) == lower(c.name)) {
      return c;
    }
  }
  throw UsageError("unknown command '" + name + "' (run 'list commands' for the dictionary)");
}

std::size_t find_param(const std::string& name) {
  for (std::size_t k = 0; k < dict::count_of(dict::kParams); ++k) {
    if (lower(name) == dict::kParams[k].name) {
      return k;
    }
  }
  throw UsageError("unknown parameter '" + name + "' (run 'list params' for the dictionary)");
}

const dict::BufferSpec& find_buffer(const std::string& name) {
  for (const dict::BufferSpec& b : dict::kBuffers) {
    if (lower(name) == b.name) {
      return b;
    }
  }
  throw UsageError("unknown buffer '" + name + "' (run 'list buffers' for the dictionary)");
}

std::string range_text(const dict::Range& r, const char* unit) {
  std::string u = (unit != nullptr && std::string(unit) != "-") ? std::string(" ") + unit : "";
  if (r.type == dict::ValueType::Tle) {
    return "two 69-character TLE lines";
  }
  if (r.type == dict::ValueType::Key) {
    return "32 bytes";
  }
  if (r.type == dict::ValueType::F32) {
    char b[96];
    std::snprintf(b, sizeof b, "[%.9g, %.9g]", static_cast<double>(r.fmin), static_cast<double>(r.fmax));
    return b + u;
  }
  return "[" + std::to_string(r.imin) + ", " + std::to_string(r.imax) + "]" + u;
}

dict::Value parse_value(const std::string& text, const dict::Range& range, const std::string& what,
                        const char* unit) {
  dict::Value v;
  v.type = range.type;
  const std::string rt = std::string(dict::to_string(range.type)) + " " + range_text(range, unit);
  char* end = nullptr;
  errno = 0;
  if (range.type == dict::ValueType::F32) {
    v.f = std::strtof(text.c_str(), &end);
    if (text.empty() || *end != '\0' || errno != 0 || !std::isfinite(v.f)) {
      throw UsageError(what + ": '" + text + "' is not a number (expected " + rt + ")");
    }
  } else if (range.type == dict::ValueType::Tle) {
    throw UsageError(what + ": TLEs are uploaded with 'tle-upload NODE FILE'");
  } else if (range.type == dict::ValueType::Key) {
    throw UsageError(what + ": keys are installed with 'rekey NODE NEW_KEY_FILE' (--root-key)");
  } else {
    const long long x = std::strtoll(text.c_str(), &end, 0);
    if (text.empty() || *end != '\0' || errno != 0) {
      throw UsageError(what + ": '" + text + "' is not an integer (expected " + rt + ")");
    }
    v.i = x;
  }
  if (dict::check_value(range, v) != dict::Reason::Ok) {
    throw UsageError(what + " = " + text + " is out of range " + rt);
  }
  return v;
}

std::string value_text(dict::ValueType t, const dict::Value& v) {
  if (t == dict::ValueType::F32) {
    char b[48];
    std::snprintf(b, sizeof b, "%.9g", static_cast<double>(v.f));
    return b;
  }
  return std::to_string(v.i);
}

double value_number(dict::ValueType t, const dict::Value& v) {
  return t == dict::ValueType::F32 ? static_cast<double>(v.f) : static_cast<double>(v.i);
}

std::string command_usage(const dict::CommandSpec& c) {
  std::string s = c.name;
  std::string detail;
  for (std::size_t a = 0; a < c.n_args; ++a) {
    const dict::ArgSpec& arg = dict::kArgs[c.first_arg + a];
    std::string up = arg.name;
    for (char& ch : up) {
      ch = static_cast<char>(std::toupper(static_cast<unsigned char>(ch)));
    }
    s += " " + up;
    detail += std::string("\n    ") + arg.name + ": " + dict::to_string(arg.range.type) + " " +
              range_text(arg.range, arg.unit);
  }
  const std::size_t idx = static_cast<std::size_t>(&c - dict::kCommands);
  std::string states;
  for (std::size_t k = 0; k < dict::kNumStates; ++k) {
    if ((c.states & (1u << k)) != 0u) {
      states += std::string(states.empty() ? "" : ", ") + dict::kStateNames[k];
    }
  }
  std::string nodes;
  for (const dict::NodeSpec& n : dict::kNodes) {
    if ((n.mask & c.nodes) != 0u) {
      nodes += std::string(nodes.empty() ? "" : ", ") + n.name;
    }
  }
  s += "  (id " + std::to_string(c.id) + "; nodes: " + nodes + "; accepted in: " + states + ")";
  s += std::string("\n    ") + text::kCommandHelp[idx] + detail;
  return s;
}

}  // namespace adcs::ground
