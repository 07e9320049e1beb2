#include "tools/experiment/report/methods_report.hpp"

#include "sim/csv.hpp"
#include "tools/scenario/atomic_file.hpp"

namespace gnplab {

GroupTable methodsTable(const MethodsFile& methods, const SweepResult& result) {
  GroupTable table({"method", "backend"}, {"key", "method", "scenario", "backend"});
  for (const SweepGroup& g : result.groups) {
    const MethodEntry& m = methods.methods[g.scenarioIndex];
    const std::string backend(backendName(g.backend));
    table.add({markdownCell(m.label), backend}, {csvField(m.key), csvField(m.label), csvField(g.scenario), backend}, g, g.test);
  }
  return table;
}

std::vector<std::filesystem::path> writeMethodsOutputs(const MethodsFile& methods, const SweepResult& result,
                                                       const std::filesystem::path& outDir) {
  std::vector<std::filesystem::path> written = writeSweepOutputs(result, outDir);
  const GroupTable table = methodsTable(methods, result);
  writeFileAtomically(outDir / "methods.md", table.markdown());
  writeFileAtomically(outDir / "methods.csv", table.csv());
  written.push_back(outDir / "methods.md");
  written.push_back(outDir / "methods.csv");
  return written;
}

}  // namespace gnplab
