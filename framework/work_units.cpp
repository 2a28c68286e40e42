#include "framework/work_units.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <exception>
#include <mutex>
#include <thread>

#include "framework/progress.hpp"

namespace tidesurf {

std::vector<std::size_t> units_to_run(std::size_t count, int rank, int ranks,
                                      const std::function<bool(std::size_t)>& is_finished) {
  std::vector<std::size_t> mine;
  const std::size_t r = static_cast<std::size_t>(std::max(rank, 0)), n = static_cast<std::size_t>(std::max(ranks, 1));
  for (std::size_t k = 0; k < count; ++k)
    if (k % n == r && !is_finished(k)) mine.push_back(k);
  return mine;
}

WorkUnitsReport run_work_units(std::size_t count, const std::function<bool(std::size_t)>& is_finished,
                               const std::function<void(std::size_t)>& run,
                               const std::function<std::string(std::size_t)>& describe, const WorkUnitsOptions& o) {
  WorkUnitsReport report;
  report.total = count;
  const std::vector<std::size_t> mine = units_to_run(count, o.rank, o.ranks, is_finished);
  report.finished_before = count - mine.size();
  report.threads = std::max(1, std::min<int>(o.threads, static_cast<int>(std::max<std::size_t>(1, mine.size()))));
  Progress progress(o.label, o.quiet);
  const auto wall0 = std::chrono::steady_clock::now();
  if (!mine.empty() && o.before_first)
    o.before_first([&progress](const std::string& detail) { progress.update(0.0, detail); });
  std::atomic<std::size_t> next{0}, done{0}, failed{0}, running{0};
  std::mutex mu;
  auto worker = [&] {
    for (std::size_t j; (j = next++) < mine.size();) {
      const std::size_t k = mine[j];
      ++running;
      try {
        run(k);
        ++done;
      } catch (const std::exception& e) {
        ++failed;
        std::lock_guard<std::mutex> lock(mu);
        report.errors.push_back(describe(k) + ": " + e.what());
      }
      --running;
      std::lock_guard<std::mutex> lock(mu);
      char detail[128];
      std::snprintf(detail, sizeof detail, "units done %zu/%zu, running %zu, failed %zu", done.load(), mine.size(),
                    running.load(), failed.load());
      progress.update(double(done + failed) / mine.size(), detail);
    }
  };
  {
    std::vector<std::thread> pool;
    for (int w = 0; w < report.threads; ++w) pool.emplace_back(worker);
    for (auto& t : pool) t.join();
  }
  progress.done();
  report.ran = done;
  report.failed = failed;
  report.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  if (o.barrier) o.barrier();
  return report;
}

}  // namespace tidesurf
