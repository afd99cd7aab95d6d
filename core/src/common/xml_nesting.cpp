#include "baseplan/common/xml_nesting.h"

#include <algorithm>

#include "baseplan/common/error.h"

namespace baseplan {

namespace {

// Position just after the first `end` at or after `from` (npos when the text ends first).
std::size_t after(const std::string& s, std::size_t from, const char* end) {
  const std::size_t at = s.find(end, from);
  return at == std::string::npos ? std::string::npos : at + std::char_traits<char>::length(end);
}

}  // namespace

void checkXmlNesting(const std::string& xml, const std::string& source, int max_levels) {
  int level = 0;
  std::size_t i = 0;
  const std::size_t n = xml.size();
  while (i < n) {
    const std::size_t lt = xml.find('<', i);
    if (lt == std::string::npos) return;
    if (xml.compare(lt, 4, "<!--") == 0) {
      i = after(xml, lt + 4, "-->");
    } else if (xml.compare(lt, 9, "<![CDATA[") == 0) {
      i = after(xml, lt + 9, "]]>");
    } else if (xml.compare(lt, 2, "<?") == 0 || xml.compare(lt, 2, "<!") == 0) {
      // A processing instruction or declaration: TinyXML ends it at the first '>' (and parses
      // what follows as content), so the scan does too and counts what TinyXML would count.
      i = after(xml, lt + 2, ">");
    } else {
      const bool closing = lt + 1 < n && xml[lt + 1] == '/';
      // The tag's end: the first '>' outside a quoted attribute value.
      char quote = 0;
      std::size_t k = lt + 1;
      for (; k < n; ++k) {
        const char c = xml[k];
        if (quote) {
          if (c == quote) quote = 0;
        } else if (c == '"' || c == '\'') {
          quote = c;
        } else if (c == '>') {
          break;
        }
      }
      if (k >= n) return;  // an unterminated tag: the parser reports it
      if (closing) {
        level = std::max(0, level - 1);
      } else {
        // An element one level down; "<x/>" is there too but leaves its level at once.
        if (level + 1 > max_levels) {
          const long line =
              1 + std::count(xml.begin(), xml.begin() + static_cast<long>(lt), '\n');
          throw InputError::field(source, "XML nesting",
                                  "at most " + std::to_string(max_levels) + " levels of elements",
                                  "level " + std::to_string(level + 1) + " at line " +
                                      std::to_string(line));
        }
        if (xml[k - 1] != '/') ++level;
      }
      i = k + 1;
    }
  }
}

std::string tinyXmlInput(const std::string& xml, const std::string& source) {
  checkXmlNesting(xml, source);
  std::string padded = xml;
  padded.append(4, '\0');
  return padded;
}

}  // namespace baseplan
