// The command line's heap on transparent huge pages (docs/ARCHITECTURE.md, "The command line"): a
// one-shot command touches a few MB of fresh memory (the file's text, the motions, the text it
// writes), and on the virtual machines meo is built on each 4 KB page fault costs about 9 us, a
// third of a whole `meo edit`. Where the kernel backs memory with 2 MB pages on request (the
// `madvise` mode of /sys/kernel/mm/transparent_hugepage/enabled, or `always`), one fault covers 512
// of those pages. The library never does this: it is the host program's heap, not meo's.
#pragma once

namespace meo::cli {

// Sets the allocator to serve large blocks from the heap and keep what is freed (for the life of a
// command), grows the heap once and asks for huge pages over it. Does nothing where that is not
// available (another C library, a sanitizer's allocator, huge pages turned off).
void keep_heap_on_huge_pages();

}  // namespace meo::cli
