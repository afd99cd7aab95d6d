#pragma once
// Perception-internal: LZF decompression (the block format of PCD's binary_compressed data).
//
// An LZF block is a sequence of runs, each starting with a control byte c:
//   c < 32   a literal run: the next c + 1 bytes are copied to the output;
//   c >= 32  a back reference: length L = c >> 5 (when 7, plus the next byte), distance
//            D = ((c & 31) << 8) + the next byte; L + 2 bytes are copied from D + 1 bytes back in
//            the output (the copy may overlap what it writes).
// Every run is checked against both buffers: damaged or hostile data gives a message, never a read
// or write outside them.

#include <cstddef>
#include <string>

namespace baseplan::perception {

/// The most bytes one byte of an LZF block can become: a back reference of 3 bytes copies at most
/// 7 + 255 + 2 = 264 bytes.
inline constexpr std::size_t kLzfMaxExpansion = 88;

/// Decompresses `in_size` bytes at `in` into exactly `out_size` bytes at `out`. Returns "" on
/// success, otherwise what was wrong ("a back reference before the start of the output at byte
/// 17", "N bytes instead of M", …).
std::string lzfDecompress(const char* in, std::size_t in_size, char* out, std::size_t out_size);

}  // namespace baseplan::perception
