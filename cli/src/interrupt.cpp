#include "interrupt.hpp"

#include <atomic>
#include <csignal>

namespace ontoplan::cli {
namespace {

std::atomic<bool> interrupted{false};
static_assert(std::atomic<bool>::is_always_lock_free, "set from a signal handler");

void stopOnInterrupt(int) {
  interrupted.store(true, std::memory_order_relaxed);
}

}  // namespace

planner::StopCondition whenInterrupted() {
  static const bool installed = [] {
    struct sigaction action {};
    action.sa_handler = stopOnInterrupt;
    sigemptyset(&action.sa_mask);
    action.sa_flags = SA_RESETHAND;  // the second Ctrl-C is the default one: it ends the process
    return sigaction(SIGINT, &action, nullptr) == 0;
  }();
  (void)installed;
  return planner::whenSet(interrupted, "interrupted (Ctrl-C)");
}

}  // namespace ontoplan::cli
