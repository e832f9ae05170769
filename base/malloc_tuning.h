#pragma once

namespace footfall {

/// Makes the C library keep the memory the program frees for its own later
/// allocations, instead of returning it to the kernel and asking for fresh
/// pages again. Call once at the start of main, before any threads.
///
/// Why: glibc serves an allocation of at least its mmap threshold with a fresh
/// mapping and unmaps it when freed; the threshold follows the largest chunk
/// freed so far, but an allocation of that same size is mapped afresh again.
/// A simulation allocates one such buffer per frame (an HDL-64E revolution's
/// returns are 12.8 MB), so every frame would touch about 3,100 new pages, and
/// on the virtual machines footfall is developed on a first touch costs about
/// 14 us: measured, `footfall bench sensors` on paris_square went from 1.2x to
/// 1.8x real time with this. Large allocations below 32 MiB (glibc's limit for
/// the setting) then come from the heap, and freed memory is trimmed only when
/// more than 1 GiB lies unused at its top.
/// @return false if the C library refused (not glibc): nothing changed.
bool KeepFreedMemory();

}  // namespace footfall
