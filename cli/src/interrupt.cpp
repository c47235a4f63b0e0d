#include "interrupt.hpp"

#include <csignal>

namespace ontoplan::cli {
namespace {

std::atomic<bool> interrupted{false};
static_assert(std::atomic<bool>::is_always_lock_free, "set from a signal handler");

void setInterrupted(int) {
  interrupted.store(true, std::memory_order_relaxed);
}

}  // namespace

std::atomic<bool>& interruptFlag() {
  return interrupted;
}

void catchInterrupts(bool repeat) {
  struct sigaction action {};
  action.sa_handler = setInterrupted;
  sigemptyset(&action.sa_mask);
  action.sa_flags = repeat ? 0 : SA_RESETHAND;
  sigaction(SIGINT, &action, nullptr);
}

planner::StopCondition whenInterrupted() {
  static const bool installed = (catchInterrupts(false), true);
  (void)installed;
  return planner::whenSet(interrupted, "interrupted (Ctrl-C)");
}

}  // namespace ontoplan::cli
