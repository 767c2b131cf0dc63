#pragma once
// The spin-wait hint for a reader that retries: it lets a hyper-threaded sibling (possibly
// the writer) run, where a yield() would be a system call and, under SCHED_FIFO, would not
// let a lower-priority writer run anyway.

namespace hoop::daemon::rt {

inline void cpu_relax() {
#if defined(__x86_64__) || defined(__i386__)
  __builtin_ia32_pause();
#elif defined(__aarch64__)
  asm volatile("yield" ::: "memory");
#endif
}

}  // namespace hoop::daemon::rt
