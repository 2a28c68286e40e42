#include "framework/work_units.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstdio>
#include <exception>
#include <functional>
#include <mutex>
#include <queue>
#include <thread>

#include "framework/progress.hpp"
#include "framework/test_hooks.hpp"

namespace tidesurf {

std::vector<std::size_t> units_to_run(std::size_t count, int rank, int ranks,
                                      const std::function<bool(std::size_t)>& is_finished) {
  std::vector<std::size_t> mine;
  const std::size_t r = static_cast<std::size_t>(std::max(rank, 0)), n = static_cast<std::size_t>(std::max(ranks, 1));
  for (std::size_t k = 0; k < count; ++k)
    if (k % n == r && !is_finished(k)) mine.push_back(k);
  return mine;
}

double work_units_left_s(std::size_t queued, const std::vector<double>& running_s, double unit_s, int threads) {
  if (!(unit_s > 0)) return NAN;
  // Free times of the threads (min-heap): a running unit's remainder, an idle thread 0.
  std::priority_queue<double, std::vector<double>, std::greater<double>> free_at;
  for (double e : running_s) free_at.push(std::max(0.0, unit_s - e));
  while (free_at.size() < static_cast<std::size_t>(std::max(1, threads))) free_at.push(0.0);
  double end = 0;
  for (std::size_t q = 0; q < queued; ++q) {
    const double t = free_at.top() + unit_s;
    free_at.pop();
    free_at.push(t);
  }
  while (!free_at.empty()) end = std::max(end, free_at.top()), free_at.pop();
  return end;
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
  using Clock = std::chrono::steady_clock;
  std::atomic<std::size_t> next{0};
  std::mutex mu;  // guards everything below and the progress line
  std::size_t done = 0, failed = 0;
  double finished_wall = 0;  // s, summed over the units that finished without error
  std::vector<bool> busy(report.threads, false);
  std::vector<Clock::time_point> started(report.threads);
  bool all_done = false;
  std::condition_variable tick;
  // The line: units done, running, failed, and the time left from the finished units' mean
  // wall (or, before one has finished, the caller's estimate of a unit).
  auto show = [&] {
    const auto now = Clock::now();
    std::vector<double> running;
    for (int w = 0; w < report.threads; ++w)
      if (busy[w]) running.push_back(std::chrono::duration<double>(now - started[w]).count());
    const bool measured = done > 0;
    double unit = measured ? finished_wall / done : o.unit_seconds;
    std::string basis = measured ? "mean of " + std::to_string(done) + " finished" : o.unit_basis;
    // A unit running longer than that shows the units are slower now (a busier machine): the
    // longest running one is the better guess.
    for (double e : running)
      if (unit > 0 && e > unit) unit = e, basis = "the longest running";
    const std::size_t begun = std::min(next.load(), mine.size());
    const double left = work_units_left_s(mine.size() - begun, running, unit, report.threads);
    char detail[200];
    std::snprintf(detail, sizeof detail, "units done %zu/%zu, running %zu, failed %zu", done, mine.size(),
                  running.size(), failed);
    std::string d = detail;
    if (unit > 0) d += ", a unit ~" + format_duration(unit) + " (" + basis + ")";
    progress.update(double(done + failed) / std::max<std::size_t>(1, mine.size()), d, left);
  };
  auto worker = [&](int w) {
    for (std::size_t j; (j = next++) < mine.size();) {
      const std::size_t k = mine[j];
      {
        std::lock_guard<std::mutex> lock(mu);
        busy[w] = true;
        started[w] = Clock::now();
      }
      std::string error;
      try {
        run(k);
      } catch (const std::exception& e) {
        error = describe(k) + ": " + e.what();
      }
      std::lock_guard<std::mutex> lock(mu);
      busy[w] = false;
      if (error.empty()) {
        ++done;
        finished_wall += std::chrono::duration<double>(Clock::now() - started[w]).count();
        test_kill_after_units(done);  // resume tests: a kill at a deterministic point
      } else {
        ++failed;
        report.errors.push_back(error);
      }
      show();
    }
  };
  {
    // A unit can take hours: the line is refreshed between units too (Progress keeps its pace).
    std::thread ticker;
    if (!o.quiet && !mine.empty())
      ticker = std::thread([&] {
        std::unique_lock<std::mutex> lock(mu);
        while (!all_done) {
          tick.wait_for(lock, std::chrono::seconds(5));
          if (!all_done) show();
        }
      });
    std::vector<std::thread> pool;
    for (int w = 0; w < report.threads; ++w) pool.emplace_back(worker, w);
    for (auto& t : pool) t.join();
    {
      std::lock_guard<std::mutex> lock(mu);
      all_done = true;
    }
    tick.notify_all();
    if (ticker.joinable()) ticker.join();
  }
  progress.done();
  report.ran = done;
  report.failed = failed;
  report.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  if (o.barrier) o.barrier();
  return report;
}

}  // namespace tidesurf
