#include "usage_check.hpp"

#include <algorithm>
#include <cctype>

namespace ontoplan::cli {

namespace {

// The option of `app` that `token` names ("--name", "--name=value", "-n"), if any.
CLI::Option* optionNamed(CLI::App* app, const std::string& token) {
  std::string name = token.substr(0, token.find('='));
  return app->get_option_no_throw(name);
}

// The subcommand of `app` called `name`, or nullptr (this CLI11 has no no-throw lookup).
CLI::App* subcommandNamed(CLI::App& app, const std::string& name) {
  for (CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; }))
    if (sub->check_name(name)) return sub;
  return nullptr;
}

bool looksLikeOption(const std::string& token) {
  if (token.size() < 2 || token[0] != '-') return false;
  // A negative number is a value (--time-limit -3 is refused by its own check).
  return !(std::isdigit(static_cast<unsigned char>(token[1])) || token[1] == '.');
}

}  // namespace

std::optional<std::string> usageMistake(CLI::App& app, int argc, char** argv) {
  CLI::App* current = &app;
  bool inSubcommand = false;
  for (int i = 1; i < argc; ++i) {
    const std::string token = argv[i];
    if (token == "--") break;
    if (token == "-h" || token == "--help" || token == "--version") return std::nullopt;
    if (looksLikeOption(token)) {
      CLI::Option* opt = optionNamed(current, token);
      if (!opt && inSubcommand) opt = optionNamed(&app, token);  // a global one
      if (!opt)
        return "unknown option " + token.substr(0, token.find('=')) +
               (inSubcommand ? " for '" + current->get_name() + "'" : std::string());
      if (opt->get_items_expected_max() > 0 && token.find('=') == std::string::npos) ++i;
      continue;
    }
    if (!inSubcommand) {
      CLI::App* sub = subcommandNamed(app, token);
      if (!sub) return "unknown command '" + token + "' (ontoplan --help lists them)";
      current = sub;
      inSubcommand = true;
    }
  }
  return std::nullopt;
}

CLI::Validator countOf(const std::string& what) {
  return CLI::Validator(
      [what](std::string& text) {
        const bool digits = !text.empty() && std::all_of(text.begin(), text.end(), [](char c) {
          return std::isdigit(static_cast<unsigned char>(c)) != 0;
        });
        return digits ? std::string() : "not a number of " + what + " (0 or more): " + text;
      },
      "");
}

std::string exitStatusFooter(const std::string& no, const std::string& limit) {
  std::string out =
      "Exit status: 0 ok; 1 bad input or usage (the file, line and column are printed); 2 ";
  out += no.empty() ? "-" : "the answer is no: " + no;
  out += "; 3 ";
  out += limit.empty() ? "-" : "a limit was hit: " + limit;
  out += ".";
  return out;
}

}  // namespace ontoplan::cli
