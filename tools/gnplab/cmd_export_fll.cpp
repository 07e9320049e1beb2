/// gnplab export-fll SCENARIO.yaml --out DIR
#include <iostream>

#include "controllers/fuzzy/fll_export.hpp"
#include "tools/gnplab/commands.hpp"
#include "tools/scenario/atomic_file.hpp"
#include "tools/experiment/run_folder.hpp"
#include "tools/scenario/scenario.hpp"

namespace gnplab::cli {

void addExportFllCommand(CLI::App& app, int& status) {
  struct Options {
    std::string scenario;
    std::filesystem::path out;
  };
  auto o = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand("export-fll", "write the scenario's fuzzy systems as fuzzylite FLL");
  cmd->add_option("scenario", o->scenario, "the scenario file")->required();
  cmd->add_option("--out", o->out, "output folder")->required();
  cmd->footer(R"(Writes every fuzzy system of the scenario's controller as DIR/NAME.fll (steering.fll,
speed.fll) in fuzzylite's FLL format: a Takagi-Sugeno engine with Constant outputs and the
WeightedAverage defuzzifier, which computes the same centre of mass as gnplab. DIR is replaced
as a whole, as by gnplab run: it must be new, empty, or an earlier gnplab output folder.)");
  cmd->callback([o, &status] {
    checkOutputPath(o->out, {o->scenario});
    const Scenario scenario = loadScenario(o->scenario);
    const std::unique_ptr<Controller> controller = scenario.controller.make();
    const std::vector<const FuzzySystem*> systems = controller->fuzzySystems();
    if (systems.empty()) throw UsageError(o->scenario + ": the controller (" + scenario.controller.type + ") has no fuzzy systems");
    // DIR is replaced as a whole, as by gnplab run: new, empty or an earlier gnplab output.
    const FolderOutputs outputs = writeIntoFolder(o->out, [&](const std::filesystem::path& staging) {
      std::vector<std::filesystem::path> written;
      for (const FuzzySystem* system : systems) {
        written.push_back(staging / (fllIdentifier(system->name()) + ".fll"));
        writeFileAtomically(written.back(), toFll(*system));
      }
      return written;
    });
    for (const auto& path : outputs.written) std::cout << path.string() << '\n';
    status = kExitOk;
  });
}

}  // namespace gnplab::cli
