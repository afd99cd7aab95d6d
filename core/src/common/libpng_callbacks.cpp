#include "baseplan/common/libpng_callbacks.h"

#include <png.h>

#include <cstdio>

namespace baseplan::libpng {

void keepErrorAndJump(png_struct_def* png, const char* message) {
  ErrorText& text = *static_cast<ErrorText*>(png_get_error_ptr(png));
  std::snprintf(text, sizeof text, "%s", message);
  png_longjmp(png, 1);
}

void ignoreWarning(png_struct_def*, const char*) {}

bool littleEndian() {
  const unsigned short one = 1;
  return *reinterpret_cast<const unsigned char*>(&one) == 1;
}

}  // namespace baseplan::libpng
