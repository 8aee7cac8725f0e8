// The one line every failed `crowd` command prints: "crowd: WHERE: what was expected, got what".
// Messages carry the user's own text (file names, field values, a scene's name), which may hold
// control characters; printed raw they would recolour or clear the terminal, or split the line.
#pragma once
#include <string>
#include <string_view>

#include <CLI/CLI.hpp>

namespace crowd::tools {

// `text` with every control character (bytes below 0x20 and 0x7f, including newlines) written as
// \xHH, so that a message is one line and reaches the terminal inert. Other bytes pass through,
// UTF-8 included.
std::string printable(std::string_view text);

// CLI11's parse error in the one-line form, naming options as the user typed them ("--k", never
// "k") and the subcommand whose --help lists them. `app` is the top-level app after parse().
std::string parse_error_line(const CLI::App& app, const CLI::ParseError& error);

}  // namespace crowd::tools
