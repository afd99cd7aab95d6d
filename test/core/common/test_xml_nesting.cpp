// The XML nesting bound (common/xml_nesting.h) against TinyXML itself: on random well-formed
// documents (comments, CDATA, processing instructions, a DOCTYPE, attribute values holding '>'
// and "/>", self-closing tags) the scan refuses exactly those whose deepest element, as TinyXML
// parsed it, lies below the bound; elements hidden where TinyXML would still parse them (after a
// processing instruction's or declaration's first '>') are counted; a 200,000-level URDF (which
// killed build_reachability_db with SIGSEGV inside TinyXML) is refused naming the line.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <tinyxml.h>

#include <random>
#include <utility>
#include <vector>

#include "baseplan/common/error.h"
#include "baseplan/common/xml_nesting.h"
#include "baseplan/robot/robot_model.h"

namespace baseplan {
namespace {

using ::testing::HasSubstr;

// Deepest element level of a parsed document (root element = 1), without recursion.
int tinyXmlDepth(const TiXmlDocument& doc) {
  int deepest = 0;
  std::vector<std::pair<const TiXmlElement*, int>> todo;
  for (const TiXmlElement* e = doc.FirstChildElement(); e; e = e->NextSiblingElement())
    todo.push_back({e, 1});
  while (!todo.empty()) {
    const auto [e, level] = todo.back();
    todo.pop_back();
    deepest = std::max(deepest, level);
    for (const TiXmlElement* c = e->FirstChildElement(); c; c = c->NextSiblingElement())
      todo.push_back({c, level + 1});
  }
  return deepest;
}

// A random well-formed document whose deepest element lies at `depth`.
std::string randomDocument(std::mt19937& rng, int depth) {
  const std::vector<std::string> noise = {
      "<!-- a comment with <tags> and /> inside -->", "<![CDATA[ <link> <joint/> ]]>",
      "text &lt; more", "<leaf/>", "<leaf a=\"x > y\" b='/>'/>", "<?pi <not a tag> ?>"};
  std::uniform_int_distribution<int> pick(0, static_cast<int>(noise.size()) - 1), coin(0, 2);
  std::string s = "<?xml version=\"1.0\"?>\n<!DOCTYPE robot>\n";
  for (int l = 1; l <= depth; ++l) {
    s += "<e" + std::to_string(l) + " name=\"a>b\" q='\"/>'>";
    if (coin(rng) == 0) s += noise[pick(rng)];
    if (coin(rng) == 0) s += "\n";
  }
  for (int l = depth; l >= 1; --l) {
    if (coin(rng) == 0) s += noise[pick(rng)];
    s += "</e" + std::to_string(l) + ">";
  }
  return s;
}

bool refused(const std::string& xml, int max_levels) {
  try {
    checkXmlNesting(xml, "t.xml", max_levels);
  } catch (const InputError&) {
    return true;
  }
  return false;
}

TEST(XmlNesting, RefusesExactlyWhatTinyXmlParsesDeeperThanTheBound) {
  std::mt19937 rng(3);
  std::uniform_int_distribution<int> depth_of(1, 40);
  int refusals = 0;
  for (int trial = 0; trial < 400; ++trial) {
    const std::string xml = randomDocument(rng, depth_of(rng));
    TiXmlDocument doc;
    doc.Parse(xml.c_str(), nullptr, TIXML_ENCODING_UTF8);
    ASSERT_FALSE(doc.Error()) << doc.ErrorDesc() << "\n" << xml;
    const int depth = tinyXmlDepth(doc);
    for (int bound : {depth - 1, depth, depth + 1}) {
      if (bound < 1) continue;
      EXPECT_EQ(refused(xml, bound), depth > bound) << "depth " << depth << ", bound " << bound
                                                    << "\n" << xml;
      refusals += depth > bound;
    }
  }
  EXPECT_GT(refusals, 300);
}

TEST(XmlNesting, DeepUrdfAndSrdfAreRefusedNamingTheLine) {
  std::string deep = "<robot name=\"r\">\n<link name=\"base\"/>\n";
  for (int i = 0; i < 200000; ++i) deep += "<a>";
  for (int i = 0; i < 200000; ++i) deep += "</a>";
  deep += "</robot>\n";
  try {
    checkXmlNesting(deep, "deep.urdf");
    FAIL() << "not refused";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("deep.urdf: XML nesting: expected at most 64 levels of "
                                    "elements, got level 65 at line 3"));
  }
  EXPECT_THROW(robot::RobotModel::fromUrdfString(deep, {}, "deep.urdf"), InputError);
  // 64 levels pass the scan (and TinyXML then parses them).
  std::string ok = "<robot name=\"r\"><link name=\"base\"/>";
  for (int i = 0; i < 63; ++i) ok += "<a>";
  for (int i = 0; i < 63; ++i) ok += "</a>";
  ok += "</robot>";
  EXPECT_NO_THROW(checkXmlNesting(ok, "ok.urdf"));
  EXPECT_FALSE(refused(ok + "<x/>", 64)) << "a self-closing tag after the root is at level 1";
  EXPECT_TRUE(refused("<r><a><b/></a></r>", 2)) << "a self-closing element is a level down";
  EXPECT_FALSE(refused("<r><a/><b/></r>", 2));
  // Elements after the first '>' of a processing instruction or a DOCTYPE's internal subset are
  // parsed by TinyXML as elements, so they count.
  for (const std::string& open : {std::string("<?pi "), std::string("<!DOCTYPE r [ ")}) {
    std::string hidden = "<robot name=\"r\">" + open;
    for (int i = 0; i < 70; ++i) hidden += "<a>";
    EXPECT_TRUE(refused(hidden + " ?>", 64)) << open;
  }
  EXPECT_TRUE(refused("<r><a b=\"/>\"><a b=\"/>\"></a></a></r>", 2)) << "a quoted \"/>\" closes no tag";
}

// TinyXML steps over a UTF-8 lead byte's whole sequence without looking at the bytes it skips: a
// text ending in a lone lead byte (0xE1: three bytes) in an element's content made it read past
// the text's terminating NUL and parse whatever lies behind (fuzz_urdf: a heap-buffer-overflow).
// Here what lies behind the text is ours: TinyXML takes it into the document (as the element's
// text) when the text is given as it is, and stops at tinyXmlInput's padding. Also 0xF0 (four
// bytes) and after an entity's '&'.
TEST(XmlNesting, TinyXmlInputStopsTinyXmlAtTheEndOfAText) {
  const std::string behind = "<b x=\"behind the text\"/></r>";
  const auto parsesBehind = [](const std::string& buffer) {
    TiXmlDocument doc;
    doc.Parse(buffer.c_str(), nullptr, TIXML_ENCODING_UTF8);
    TiXmlPrinter printed;  // the document as TinyXML holds it
    doc.Accept(&printed);
    return std::string(printed.CStr()).find("behind the text") != std::string::npos;
  };
  for (const std::string text : {"<r>x\xe1", "<r>\xe1", "<r>&\xe1", "<r>x\xf0"}) {
    SCOPED_TRACE(text);
    // The text, its terminating NUL, then other bytes (as in memory after a std::string's buffer).
    EXPECT_TRUE(parsesBehind(text + std::string(1, '\0') + behind))
        << "TinyXML no longer reads past a truncated sequence: tinyXmlInput's padding may go";
    const std::string padded = tinyXmlInput(text, "t.xml");
    ASSERT_EQ(padded.size(), text.size() + 4);
    EXPECT_EQ(padded.compare(0, text.size(), text), 0);
    EXPECT_FALSE(parsesBehind(padded + behind));
  }
  // The URDF reader refuses such a file (malformed) instead of reading on.
  EXPECT_THROW(
      robot::RobotModel::fromUrdfString("<robot name=\"r\"><link name=\"a\">x\xe1", {}, "t.urdf"),
      InputError);
}

}  // namespace
}  // namespace baseplan
