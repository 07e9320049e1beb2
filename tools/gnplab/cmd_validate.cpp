/// gnplab validate SCENARIO.yaml...
#include <iostream>

#include "tools/gnplab/commands.hpp"
#include "tools/scenario/scenario.hpp"

namespace gnplab::cli {

void addValidateCommand(CLI::App& app, int& status) {
  auto files = std::make_shared<std::vector<std::string>>();
  CLI::App* cmd = app.add_subcommand("validate", "check scenario files without running them");
  cmd->add_option("scenarios", *files, "scenario files")->required();
  cmd->footer(R"(Checks each file: YAML syntax, unknown keys, types and ranges. Prints "ok: FILE" for each
valid file and a located error (file:line:column: key: problem) for the first problem of an
invalid one. A valid file that will not do all it asks (pictures too large to draw) gets
located warnings and "ok, with warnings: FILE". Exit status 2 if any file is invalid.)");
  cmd->callback([files, &status] {
    status = kExitOk;
    for (const std::string& path : *files) {
      try {
        const Scenario scenario = loadScenario(path);
        for (const std::string& w : scenario.warnings) std::cerr << w << '\n';
        std::cout << (scenario.warnings.empty() ? "ok: " : "ok, with warnings: ") << path << '\n';
      } catch (const ConfigError& e) {
        std::cerr << e.what() << '\n';
        status = kExitUsage;
      }
    }
  });
}

}  // namespace gnplab::cli
