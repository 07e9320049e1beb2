/// gnplab render TRACE.csv... --out FILE.png
#include <fstream>
#include <iostream>
#include <limits>
#include <optional>

#include "tools/gnplab/commands.hpp"
#include "tools/experiment/report/run_report.hpp"
#if GNPLAB_WITH_RENDER
#include "render/offscreen_context.hpp"
#include "render/trace_image.hpp"
#include "tools/experiment/report/pictures.hpp"
#endif
#include "tools/scenario/input_file.hpp"
#include "tools/scenario/scenario.hpp"

namespace gnplab::cli {

namespace {

struct RenderOptions {
  std::vector<std::string> traces;
  std::vector<std::string> labels;
  std::filesystem::path out;
  std::optional<std::string> scenario;
  std::optional<double> pxPerCm;
  std::optional<int> widthPx;
  long from = 0;
  long to = std::numeric_limits<long>::max();
  std::string caption;
  std::string format = "png";
};

int render(const RenderOptions& o) {
  if (o.labels.size() > o.traces.size()) throw UsageError("render: more --label options than traces");
  if (o.from > o.to) throw UsageError("render: --from is after --to");
  std::vector<std::string> inputs = o.traces;
  if (o.scenario) inputs.push_back(*o.scenario);
  checkOutputPath(o.out, inputs);
  Field field;
  TraceImageConfig options;
  if (o.scenario) {
    const Scenario scenario = loadScenario(*o.scenario);
    field = scenario.world.field;
    options = scenario.render.trace;
  }
  if (o.pxPerCm) options.pxPerCm = *o.pxPerCm;
  if (o.widthPx) options.widthPx = *o.widthPx;
  options.caption = o.caption;

  std::vector<Trace> loaded;
  loaded.reserve(o.traces.size());
  for (const std::string& path : o.traces) {
    // In bounded memory whatever the trace's length: every k-th step, as a run draws a long episode.
    loaded.push_back(readTracePicture(path, o.from, o.to, TraceRecorder::kDefaultMaxRows));
    if (loaded.back().rows.empty()) throw UsageError(path + ": no steps between --from and --to");
  }
#if !GNPLAB_WITH_RENDER
  throw PicturesNotBuilt();  // every input was read and checked: only the drawing is missing
#else
  std::vector<TraceLayer> layers;
  for (std::size_t i = 0; i < o.traces.size(); ++i) {
    const std::filesystem::path p(o.traces[i]);
    const std::string fallback = p.stem() == "trace" && p.has_parent_path() ? p.parent_path().filename().string()
                                                                            : p.stem().string();
    layers.push_back({&loaded[i], i < o.labels.size() ? o.labels[i] : fallback});
  }
  const TraceImageLayout layout(field, options, static_cast<int>(layers.size()));
  if (const std::string cost = imageCost(layout.width(), layout.height()); !cost.empty()) {
    std::cerr << "gnplab: warning: " << o.out.string() << " " << cost << '\n';
  }
  OffscreenContext context;
  std::vector<std::filesystem::path> written;
  writeFigure(context, o.out, drawTraceImage(field, layers, options), *parseEnum(kPictureFormatNames, o.format), written);
  for (const auto& path : written) std::cout << path.string() << '\n';
  return kExitOk;
#endif
}

}  // namespace

void addRenderCommand(CLI::App& app, int& status) {
  auto o = std::make_shared<RenderOptions>();
  CLI::App* cmd = app.add_subcommand("render", "redraw saved traces (several: one image, a legend)");
  cmd->add_option("traces", o->traces, "trace.csv files written by gnplab run")->required();
  cmd->add_option("--out", o->out, "the image to write")->required();
  cmd->add_option("--label", o->labels, "legend name of the next trace, once per trace (default: the trace's folder name)");
  cmd->add_option("--caption", o->caption, "a line under the pitch");
  auto* px = cmd->add_option("--px-per-cm", o->pxPerCm, "scale (default 4: the pitch is 880 x 720 px)")->check(CLI::Range(0.5, 100.0));
  cmd->add_option("--width-px", o->widthPx, "image width instead: the scale is chosen to fill it")
      ->check(CLI::Range(200, kMaxImageSide))
      ->excludes(px);
  cmd->add_option("--from", o->from, "draw only the steps from this one")->check(CLI::NonNegativeNumber);
  cmd->add_option("--to", o->to, "draw only the steps up to this one")->check(CLI::NonNegativeNumber);
  cmd->add_option("--scenario", o->scenario, "take the pitch size and render settings from a scenario");
  cmd->add_option("--format", o->format, "png (default), svg (vector, beside: FILE.svg) or both")->check(CLI::IsMember({"png", "svg", "both"}));
  cmd->footer("Redraws traces written by gnplab run. Several traces go into one image, each in its own\n"
              "colour with a legend (e.g. the kinematic and Box2D runs of one scenario).");
  cmd->callback([o, &status] { status = render(*o); });
}

}  // namespace gnplab::cli
