// The report's HTML helpers against the test vectors of RFC 4648 section 10 and hand-written
// escapes.
#include <gtest/gtest.h>

#include "baseplan/report/html.h"

namespace baseplan::report {
namespace {

TEST(Html, Base64MatchesRfc4648Vectors) {
  EXPECT_EQ(base64(""), "");
  EXPECT_EQ(base64("f"), "Zg==");
  EXPECT_EQ(base64("fo"), "Zm8=");
  EXPECT_EQ(base64("foo"), "Zm9v");
  EXPECT_EQ(base64("foob"), "Zm9vYg==");
  EXPECT_EQ(base64("fooba"), "Zm9vYmE=");
  EXPECT_EQ(base64("foobar"), "Zm9vYmFy");
  // Bytes above 0x7f (a PNG signature): 89 50 4E 47 0D 0A 1A 0A.
  EXPECT_EQ(base64(std::string("\x89PNG\r\n\x1a\n", 8)), "iVBORw0KGgo=");
  EXPECT_EQ(base64(std::string("\xff\xfe\xfd", 3)), "//79");
}

TEST(Html, DataUriAndEscapes) {
  EXPECT_EQ(dataUri("foo"), "data:image/png;base64,Zm9v");
  EXPECT_EQ(dataUri("foo", "text/plain"), "data:text/plain;base64,Zm9v");
  EXPECT_EQ(htmlEscape("a<b & \"c\" > 'd'"), "a&lt;b &amp; &quot;c&quot; &gt; &#39;d&#39;");
  EXPECT_EQ(htmlEscape("σ = 0.10 m"), "σ = 0.10 m");  // UTF-8 passes unchanged
}

}  // namespace
}  // namespace baseplan::report
