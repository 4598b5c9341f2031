// The library's file I/O (rvk_ball_table_save_file / _load_file; any later file entry point uses
// the same two functions). POSIX only. Compiled for the baseline only.
#ifndef RVK_KERNELS_API_FILE_IO_H
#define RVK_KERNELS_API_FILE_IO_H

#include <cstddef>
#include <cstdint>

namespace rvk {

// Replaces `path` with exactly `n` bytes of `data`, atomically: the bytes go into a new
// temporary file in path's directory (".rvk-tmp-<pid>-<n>-<random>", created with O_CREAT |
// O_EXCL | O_NOFOLLOW, so never through a planted file or symlink, and unique, so concurrent
// saves never share one), which is fsync'ed and renamed over path (a symlink at path is itself
// replaced, its target untouched). On any failure the temporary is removed, and nothing else:
// no file the library did not create is ever removed or truncated. File mode 0666 & ~umask, as
// fopen gives. RVK_OK, RVK_ERR_IO or RVK_ERR_OUT_OF_MEMORY.
int32_t write_file_atomic(const char* path, const uint8_t* data, size_t n);

// Reads a regular file: opened non-blocking (a FIFO or device never blocks the call), refused
// unless fstat says it is a regular file, then at most `cap` bytes read into buf (*n = bytes
// read; a file longer than cap gives *n = cap, so callers pass their largest valid size + 1 to
// detect longer files). RVK_OK or RVK_ERR_IO (cannot open, not a regular file, read error).
int32_t read_regular_file(const char* path, uint8_t* buf, size_t cap, size_t* n);

}  // namespace rvk

#endif  // RVK_KERNELS_API_FILE_IO_H
