// What walking a YAML document could not survive is refused before any node is walked, in every
// reader (they all parse through ConfigNode): a cyclic alias (yaml-cpp shares the node, and a
// walk recurses for ever), an alias bomb, and a document too large to read in bounded memory.
#include <gtest/gtest.h>

#include <chrono>
#include <string>

#include "tests/support/cli_support.hpp"
#include "tools/scenario/checkpoint_file.hpp"
#include "tools/scenario/config_node.hpp"
#include "tools/scenario/gnp_individual_file.hpp"
#include "tools/scenario/methods_file.hpp"
#include "tools/scenario/scenario.hpp"

using namespace gnplab;
using namespace gnplab::test;

namespace {

/// The message of the ConfigError `read` throws ("" if it throws none).
template <class F>
std::string errorOf(F read) {
  try {
    read();
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

/// Nine levels of ten aliases: 10^9 nodes in a few hundred bytes.
std::string aliasBomb() {
  std::string text = "version: 2\na0: &a0 [x,x,x,x,x,x,x,x,x,x]\n";
  for (int level = 1; level < 9; ++level) {
    const std::string name = std::to_string(level), below = std::to_string(level - 1);
    text.append("a").append(name).append(": &a").append(name).append(" [");
    for (int i = 0; i < 10; ++i) text.append(i ? ",*a" : "*a").append(below);
    text += "]\n";
  }
  return text;
}

}  // namespace

TEST(YamlLimits, ACyclicAliasIsALocatedErrorAnywhere) {
  for (const auto& [yaml, where] : std::vector<std::pair<std::string, std::string>>{
           {"x: &a [*a]\n", "f.yaml:1:8: error: "},
           {"version: 2\ncontroller: &c\n  type: chase\n  inner: *c\n", "f.yaml:4:10: error: "},
           {"version: 2\ntask:\n  environments: &e\n    - {name: a}\n    - [*e]\n", "f.yaml:5:8: error: "},
           {"a: {b: {c: &deep [1, {d: *deep}]}}\n", "f.yaml:1:26: error: "}}) {
    const std::string text = yaml;  // (clang 14 cannot capture a structured binding)
    const std::string e = errorOf([&] { ConfigNode::loadString(text, "f.yaml"); });
    EXPECT_EQ(e.rfind(where, 0), 0u) << text << "\n" << e;
    EXPECT_NE(e.find("cyclic alias"), std::string::npos) << e;
  }
  // An alias to a node that is complete is no cycle, and reads as its copy.
  const ConfigNode ok = ConfigNode::loadString("a: &a {x: 1}\nb: [*a, *a]\n", "f.yaml");
  EXPECT_EQ(ok.sequence("b")[1].number("x", 0, 0, 10), 1.0);
}

TEST_F(Cli, EveryReaderRefusesACyclicAliasWithItsLocation) {
  const fs::path cyclic = write("cyclic.yaml", "format: x\nversion: 1\nq: &a [*a]\n");
  const std::string at = cyclic.string() + ":3:8: error: ";
  const Scenario gnp = loadScenario(GNPLAB_SOURCE_DIR "/scenarios/sec3_4_gnp.yaml");
  for (const std::string& e : {errorOf([&] { loadScenario(cyclic.string()); }),
                               errorOf([&] { readCheckpoint(cyclic.string()); }),
                               errorOf([&] { readMethodsFile(cyclic.string()); }),
                               errorOf([&] { readGnpIndividual(cyclic.string(), *gnp.controller.gnp->library); })}) {
    EXPECT_EQ(e.rfind(at, 0), 0u) << e;
  }
  // And the executable: exit status 2 and the location, no crash (it was SIGSEGV).
  const Result r = runGnplab("validate " + cyclic.string(), 30);
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_EQ(r.output.rfind(at, 0), 0u) << r.output;
}

TEST(YamlLimits, AnAliasBombIsRefusedAtTheAliasThatPassesTheLimitWithinASecond) {
  const auto start = std::chrono::steady_clock::now();
  const std::string e = errorOf([] { ConfigNode::loadString(aliasBomb(), "bomb.yaml"); });
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 1.0);
  EXPECT_EQ(e.rfind("bomb.yaml:7:", 0), 0u) << e;  // level 6: 10^6 nodes, the first past the limit
  EXPECT_NE(e.find(std::to_string(kMaxYamlNodes)), std::string::npos) << e;
}

TEST(YamlLimits, ADocumentOfMoreNodesThanTheLimitIsRefusedWhereItPassesIt) {
  // A list of numbers with one more item than the limit allows (the root mapping, the key and
  // the list are nodes too): the error names the line of the item that passes it.
  std::string text = "version: 2\nnumbers:\n";
  const std::uint64_t items = kMaxYamlNodes;
  for (std::uint64_t i = 0; i < items; ++i) text += "  - 1\n";
  const std::string e = errorOf([&] { ConfigNode::loadString(text, "big.yaml"); });
  EXPECT_EQ(e.rfind("big.yaml:" + std::to_string(kMaxYamlNodes - 2) + ":5: error: ", 0), 0u) << e.substr(0, 200);
  // With the limit's nodes exactly it is read: the root, two keys, their values and the items.
  text.resize(text.size() - 5 * 6);
  EXPECT_EQ(ConfigNode::loadString(text, "big.yaml").sequence("numbers").size(), kMaxYamlNodes - 5);
}
