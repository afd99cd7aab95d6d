#pragma once
// What the PNG encoder (common/png_encode.h) and perception's PNG decoder share around libpng:
// its error callback, which keeps the message for the caller's InputError instead of printing it,
// a silent warning callback, and the byte-order test for 16-bit samples. No <png.h> here (libpng
// is linked PRIVATE): the callbacks take png_struct_def, the struct behind libpng's png_structp.

#include <cstddef>

struct png_struct_def;

namespace baseplan::libpng {

/// The buffer the error callback writes libpng's message into (passed to png_create_*_struct as
/// error_ptr). It lives outside the frame libpng's longjmp skips.
inline constexpr std::size_t kErrorBytes = 200;
using ErrorText = char[kErrorBytes];

/// libpng's error callback: copies `message` into the ErrorText given as error_ptr and longjmps
/// to the caller's setjmp(png_jmpbuf(png)).
[[noreturn]] void keepErrorAndJump(png_struct_def* png, const char* message);

/// libpng's warning callback: says nothing (a warning is not an error; libpng carries on).
void ignoreWarning(png_struct_def* png, const char* message);

/// Whether 16-bit samples are stored low byte first here (libpng's are big-endian: png_set_swap).
bool littleEndian();

}  // namespace baseplan::libpng
