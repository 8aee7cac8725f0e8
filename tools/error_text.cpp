#include "tools/error_text.h"

#include <cstdio>
#include <regex>
#include <vector>

namespace crowd::tools {

std::string printable(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    const auto byte = static_cast<unsigned char>(c);
    if (byte < 0x20 || byte == 0x7f) {
      char escaped[5];
      std::snprintf(escaped, sizeof(escaped), "\\x%02x", byte);
      out += escaped;
    } else {
      out += c;
    }
  }
  return out;
}

namespace {

// The subcommand the user was in when parsing failed: the deepest one parsed ("crowd curve
// vectorize"), whose --help lists what it takes.
const CLI::App* deepest_command(const CLI::App& app) {
  for (const CLI::App* sub : app.get_subcommands())
    if (sub->parsed()) return deepest_command(*sub);
  return &app;
}

std::string command_path(const CLI::App& command) {
  std::string path = command.get_name();
  for (const CLI::App* parent = command.get_parent(); parent; parent = parent->get_parent())
    path = parent->get_name() + " " + path;
  return path;
}

// The option CLI11 means by `name` ("--k", "k", "curve"), looked up in `command` and its parents.
const CLI::Option* find_option(const CLI::App& command, const std::string& name) {
  std::string bare = name;
  while (!bare.empty() && bare.front() == '-') bare.erase(bare.begin());
  for (const CLI::App* app = &command; app; app = app->get_parent())
    for (const CLI::Option* option : app->get_options()) {
      for (const auto& n : option->get_lnames())
        if (n == bare) return option;
      for (const auto& n : option->get_snames())
        if (n == bare) return option;
      if (option->get_lnames().empty() && option->get_snames().empty() && option->get_name() == bare) return option;
    }
  return nullptr;
}

// The option as the user may have typed it: "--k", "-o/--output", or a positional's name ("curve").
std::string typed_name(const CLI::Option* option, const std::string& fallback) {
  if (!option) return fallback;
  std::string names;
  for (const auto& n : option->get_snames()) names += (names.empty() ? "-" : "/-") + n;
  for (const auto& n : option->get_lnames()) names += (names.empty() ? "--" : "/--") + n;
  return names.empty() ? option->get_name() : names;
}

std::string value_words(const CLI::Option* option) {
  const std::string type = option ? option->get_type_name() : "";
  if (type == "INT" || type == "UINT") return "an integer";
  if (type == "FLOAT") return "a number";
  return "a value";
}

}  // namespace

std::string parse_error_line(const CLI::App& app, const CLI::ParseError& error) {
  const CLI::App& command = *deepest_command(app);
  const std::string where = command_path(command);
  const std::string help = "; `" + where + " --help` lists what it takes";
  const std::string message = error.what();
  std::smatch m;
  std::string line;
  if (std::regex_match(message, m, std::regex("The following arguments? (?:was|were) not expected: ([\\s\\S]*)"))) {
    const std::string extra = m[1];
    line = extra + ": not an option or argument of " + where + help;
  } else if (std::regex_match(message, m, std::regex("Could not convert: (\\S+) = ([\\s\\S]*)"))) {
    const CLI::Option* option = find_option(command, m[1]);
    line = typed_name(option, m[1]) + ": expected " + value_words(option) + ", got " + std::string(m[2]);
  } else if (std::regex_match(message, m, std::regex("(\\S+): \\d+ required (\\S+) missing"))) {
    const CLI::Option* option = find_option(command, m[1]);
    line = typed_name(option, m[1]) + ": expected " + value_words(option) + " after it, got none";
  } else if (std::regex_match(message, m, std::regex("(\\S+): At Most 1 required but received \\d+"))) {
    line = typed_name(find_option(command, m[1]), m[1]) + ": expected once, given more than once";
  } else if (message == "A subcommand is required" || message == "A subcommand") {
    std::string names;
    for (const CLI::App* sub : command.get_subcommands([](const CLI::App*) { return true; })) names += (names.empty() ? "" : ", ") + sub->get_name();
    const std::vector<std::string> rest = command.remaining();
    line = rest.empty() ? "expected a command (" + names + ")" + help
                        : rest.front() + ": expected a command (" + names + ")" + help;
  } else if (std::regex_match(message, m, std::regex("(\\S+) is required"))) {
    const CLI::Option* option = find_option(command, m[1]);
    line = typed_name(option, m[1]) + ": required, got none" + help;
  } else {
    line = where + ": " + message + help;
  }
  return "crowd: " + printable(line);
}

}  // namespace crowd::tools
