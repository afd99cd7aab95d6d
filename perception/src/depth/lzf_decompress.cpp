#include "lzf_decompress.h"

namespace baseplan::perception {

std::string lzfDecompress(const char* in, std::size_t in_size, char* out, std::size_t out_size) {
  const auto* ip = reinterpret_cast<const unsigned char*>(in);
  std::size_t i = 0, o = 0;
  while (i < in_size) {
    const std::size_t at = i;
    const unsigned c = ip[i++];
    if (c < 32) {
      const std::size_t n = c + 1;
      if (n > in_size - i)
        return "a literal run of " + std::to_string(n) +
               " bytes past the end of the block at byte " + std::to_string(at);
      if (n > out_size - o)
        return "more than the " + std::to_string(out_size) + " bytes announced (at byte " +
               std::to_string(at) + ")";
      for (std::size_t k = 0; k < n; ++k) out[o++] = static_cast<char>(ip[i++]);
      continue;
    }
    std::size_t n = c >> 5;
    if (n == 7) {
      if (i >= in_size) return "a back reference cut off at byte " + std::to_string(at);
      n += ip[i++];
    }
    if (i >= in_size) return "a back reference cut off at byte " + std::to_string(at);
    const std::size_t distance = ((std::size_t{c} & 31) << 8) + ip[i++] + 1;
    n += 2;
    if (distance > o)
      return "a back reference before the start of the output at byte " + std::to_string(at);
    if (n > out_size - o)
      return "more than the " + std::to_string(out_size) + " bytes announced (at byte " +
             std::to_string(at) + ")";
    for (std::size_t k = 0; k < n; ++k, ++o) out[o] = out[o - distance];
  }
  if (o != out_size)
    return std::to_string(o) + " bytes instead of the " + std::to_string(out_size) + " announced";
  return {};
}

}  // namespace baseplan::perception
