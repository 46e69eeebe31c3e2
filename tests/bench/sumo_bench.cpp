// Reading SUMO additional files (Google Benchmark): spaces per second as the
// count grows. Slot ids are hashed, so the rate holds from 2,000 to 20,000
// spaces; a linear id lookup made 20,000 spaces take seconds.
// Run: build/tests/bench/parkrl_bench_sumo
#include <benchmark/benchmark.h>

#include <string>

#include "sumo/readers.h"

namespace parkrl {
namespace {

const char* kNet = R"(<net version="1.9">
  <edge id="e" from="a" to="b">
    <lane id="e_0" index="0" speed="5" length="60.00" width="3.20" shape="0.00,-1.60 60.00,-1.60"/>
  </edge>
</net>
)";

void load_spaces(benchmark::State& state) {
  const int per_area = static_cast<int>(state.range(0)) / 2;
  std::string add = "<additional>\n";
  for (int a = 0; a < 2; ++a) {
    add += "<parkingArea id=\"pa" + std::to_string(a) + "\" lane=\"e_0\">\n";
    for (int i = 0; i < per_area; ++i) {
      add += "<space x=\"" + std::to_string(0.01 * i) + "\" y=\"" + std::to_string(-5 - 3 * a) + "\"/>\n";
    }
    add += "</parkingArea>\n";
  }
  add += "</additional>\n";
  const auto lanes = read_net_lanes(kNet, "t.net.xml");
  for (auto _ : state) {
    benchmark::DoNotOptimize(build_lot("t", lanes, read_additional(add, "t.add.xml"), "t.add.xml"));
  }
  state.counters["spaces/s"] =
      benchmark::Counter(static_cast<double>(state.iterations()) * 2 * per_area, benchmark::Counter::kIsRate);
}
BENCHMARK(load_spaces)->Arg(2000)->Arg(20000)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace parkrl
