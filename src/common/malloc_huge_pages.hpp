#pragma once
// For isocurate's executables only (defined in huge_page_new.cpp, which they link).

namespace isocurate {

/// Re-executes the process (once) with glibc's own huge-page policy for malloc's heaps,
/// `GLIBC_TUNABLES=glibc.malloc.hugetlb=1` (glibc 2.35 and later; older ones ignore it), unless
/// the tunable is already set or ISOCURATE_NO_REEXEC is (e.g. under valgrind, which an exec of
/// /proc/self/exe would leave). Returns if the exec fails; call first thing in main.
void reexecWithMallocHugePages(char** argv);

}  // namespace isocurate
