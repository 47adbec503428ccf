// Google Benchmark micro-benchmarks of the framework's hot paths, each beside its baseline where one
// exists. `make bench` runs them after the splkit bench figures.

#include <benchmark/benchmark.h>

#include <any>
#include <mutex>
#include <string>
#include <unordered_map>

#include "framework/Controller.h"
#include "framework/Memory.h"

using namespace splkit;

namespace {

struct Fixture {
  Memory memory;
  std::vector<Key<double>> keys;
  explicit Fixture(int n) {
    for (int i = 0; i < n; ++i)
      keys.push_back(memory.key<double>("key." + std::to_string(i)));
    std::unordered_map<KeyId, int> owners;
    for (const auto& k : keys)
      owners[k.id()] = 1;
    memory.freeze({"writer", "reader"}, owners);
    for (const auto& k : keys)
      memory.view(1).write(k, 1.0);
  }
};

void BM_TypedRead(benchmark::State& state) {
  Fixture f(100);
  MemoryView& v = f.memory.view(1);
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(v.read(f.keys[i++ % 100]).value());
  }
}
BENCHMARK(BM_TypedRead);

void BM_StringKeyedRead(benchmark::State& state) {
  std::mutex m;
  std::unordered_map<std::string, std::any> map;
  std::vector<std::string> names;
  for (int i = 0; i < 100; ++i) {
    names.push_back("key." + std::to_string(i));
    map[names.back()] = 1.0;
  }
  std::size_t i = 0;
  for (auto _ : state) {
    std::lock_guard lock(m);
    benchmark::DoNotOptimize(std::any_cast<double>(map.at(names[i++ % 100])));
  }
}
BENCHMARK(BM_StringKeyedRead);

// End-of-cycle publish cost with all keys changed, by key count.
void BM_PublishChanged(benchmark::State& state) {
  Fixture f(static_cast<int>(state.range(0)));
  MemoryView& w = f.memory.view(1);
  double x = 0;
  for (auto _ : state) {
    for (const auto& k : f.keys)
      w.write(k, ++x);
    w.publish();
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
}
BENCHMARK(BM_PublishChanged)->Arg(10)->Arg(100)->Arg(1000);

// Start-of-cycle acquire when the other producer published.
void BM_AcquireFresh(benchmark::State& state) {
  Fixture f(100);
  for (auto _ : state) {
    f.memory.view(1).publish();
    benchmark::DoNotOptimize(f.memory.view(2).acquire());
  }
}
BENCHMARK(BM_AcquireFresh);

}  // namespace

BENCHMARK_MAIN();
