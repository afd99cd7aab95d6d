#pragma once
// What an XML text must pass before TinyXML sees it: a bound on how deeply its elements nest, and
// (tinyXmlInput) NUL padding behind it.
//
// Why: TinyXML (which urdfdom reads URDF with, and which reads SRDF) parses and frees elements
// recursively, one C++ call per level. A URDF with 200,000 nested elements killed
// build_reachability_db with SIGSEGV (stack overflow). URDF and SRDF are a few levels deep
// (robot > link > collision > geometry > mesh), so a bound of kMaxXmlNesting levels refuses only
// such files.
//
// The scan counts start tags minus end tags as TinyXML delimits them: outside comments
// (<!-- to -->) and CDATA sections (<![CDATA[ to ]]>); a processing instruction or declaration
// (<?...>, <!DOCTYPE ...>) ends at its first '>'; a start tag ends at the first '>' outside a
// quoted attribute value, and one that ends in "/>" is an element one level down that closes at
// once. Where it is unsure it counts a level more, never one less. It does not check the XML
// otherwise: malformed text is left to the parser, which reports it.

#include <string>

namespace baseplan {

inline constexpr int kMaxXmlNesting = 64;

/// Throws InputError::field(source, "XML nesting", "at most <max_levels> levels of elements",
/// "level <max_levels + 1> at line L") when elements nest deeper than `max_levels`.
void checkXmlNesting(const std::string& xml, const std::string& source,
                     int max_levels = kMaxXmlNesting);

/// `xml` as TinyXML may be given it (URDF through urdfdom, SRDF): checked by checkXmlNesting, and
/// followed by 4 NUL bytes. Why: TinyXML 2.6 steps over a UTF-8 lead byte's whole sequence (up to 4
/// bytes) without looking at the bytes it skips, so a text ending in a truncated sequence (a lone
/// 0xE1 as its last byte) made it read past the end of the text (a heap-buffer-overflow found by
/// fuzz_urdf). With the padding every such step ends on a NUL, where TinyXML stops. Throws as
/// checkXmlNesting.
std::string tinyXmlInput(const std::string& xml, const std::string& source);

}  // namespace baseplan
