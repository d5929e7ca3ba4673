// Google Benchmarks of the renderer: drawing a 1280×832 kick-off picture (read back into
// memory) and encoding it as PNG, measured apart. The software driver is pinned to
// llvmpipe on one core (GALLIUM_DRIVER=llvmpipe LP_NUM_THREADS=0) unless the environment
// already says otherwise; the label names the driver that drew.
#include <benchmark/benchmark.h>

#include <cstdlib>

#include "render/demo_frame.hpp"
#include "render/match_renderer.hpp"

namespace {

render::MatchRenderOptions bench_options() {
  ::setenv("GALLIUM_DRIVER", "llvmpipe", 0);
  ::setenv("LP_NUM_THREADS", "0", 0);
  render::MatchRenderOptions o;
  o.canvas.width = 1280;
  o.canvas.height = 832;
  return o;
}

std::string label(render::MatchRenderer& r) {
  const char* threads = std::getenv("LP_NUM_THREADS");
  return r.canvas().renderer() + ", LP_NUM_THREADS=" + (threads ? threads : "(unset)");
}

void BM_RenderDraw(benchmark::State& state) {
  render::MatchRenderer renderer(bench_options());
  render::Frame frame = render::kickoff_frame();
  render::BallTrail trail(10);
  trail.apply(frame);
  render::Image image;
  renderer.draw(frame, image);  // warm: shaders compiled, glyphs in the atlas
  for (auto _ : state) {
    renderer.draw(frame, image);
    benchmark::DoNotOptimize(image.rgba.data());
  }
  state.SetLabel(label(renderer));
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_RenderDraw)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()->UseRealTime();

void BM_PngEncode(benchmark::State& state) {
  render::MatchRenderer renderer(bench_options());
  const render::Image image = renderer.draw(render::kickoff_frame());
  std::size_t bytes = 0;
  for (auto _ : state) {
    const std::vector<std::uint8_t> png = render::encode_png(image);
    bytes = png.size();
    benchmark::DoNotOptimize(png.data());
  }
  state.counters["png_bytes"] = static_cast<double>(bytes);
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_PngEncode)->Unit(benchmark::kMillisecond);

// Both together, as `pitch render` and `pitch match --frames` spend them per frame.
void BM_RenderFrameToPng(benchmark::State& state) {
  render::MatchRenderer renderer(bench_options());
  const render::Frame frame = render::kickoff_frame();
  render::Image image;
  renderer.draw(frame, image);
  for (auto _ : state) {
    renderer.draw(frame, image);
    const std::vector<std::uint8_t> png = render::encode_png(image);
    benchmark::DoNotOptimize(png.data());
  }
  state.SetLabel(label(renderer));
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_RenderFrameToPng)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()->UseRealTime();

}  // namespace
