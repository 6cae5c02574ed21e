#include "rmpcatch/sim/mjcf_text.hpp"

#include <cctype>
#include <cstddef>
#include <optional>
#include <regex>

namespace rmpcatch::sim {

namespace {

struct StartTag {
  std::size_t begin = 0;  ///< the '<'
  std::size_t end = 0;    ///< one past the '>'
  bool self_closing = false;
};

bool isSpace(char c) { return std::isspace(static_cast<unsigned char>(c)) != 0; }

// One past the '>' that closes the tag opened at `from` ('>' inside quotes does not count).
std::size_t tagEnd(const std::string& xml, std::size_t from) {
  char quote = 0;
  for (std::size_t i = from; i < xml.size(); ++i) {
    const char c = xml[i];
    if (quote) {
      if (c == quote) quote = 0;
    } else if (c == '"' || c == '\'') {
      quote = c;
    } else if (c == '>') {
      return i + 1;
    }
  }
  return std::string::npos;
}

// The start tags <element ...> of the document outside comments, CDATA and
// declarations. Enough XML for MJCF; MuJoCo's own parser then sees the result.
std::vector<StartTag> startTags(const std::string& xml, const std::string& element) {
  std::vector<StartTag> tags;
  std::size_t pos = 0;
  while ((pos = xml.find('<', pos)) != std::string::npos) {
    if (xml.compare(pos, 4, "<!--") == 0) {
      const std::size_t close = xml.find("-->", pos + 4);
      if (close == std::string::npos) break;
      pos = close + 3;
      continue;
    }
    if (xml.compare(pos, 9, "<![CDATA[") == 0) {
      const std::size_t close = xml.find("]]>", pos + 9);
      if (close == std::string::npos) break;
      pos = close + 3;
      continue;
    }
    const std::size_t end = tagEnd(xml, pos + 1);
    if (end == std::string::npos) break;
    const std::size_t after = pos + 1 + element.size();
    if (xml.compare(pos + 1, element.size(), element) == 0 && after < xml.size() &&
        (isSpace(xml[after]) || xml[after] == '/' || xml[after] == '>')) {
      tags.push_back({pos, end, xml[end - 2] == '/'});
    }
    pos = end;
  }
  return tags;
}

// The value of attribute `key` in a start tag's text.
std::optional<std::string> attribute(const std::string& tag, const std::string& key) {
  std::size_t i = 1;
  while (i < tag.size() && !isSpace(tag[i]) && tag[i] != '/' && tag[i] != '>') ++i;  // element name
  while (i < tag.size()) {
    while (i < tag.size() && isSpace(tag[i])) ++i;
    const std::size_t name0 = i;
    while (i < tag.size() && tag[i] != '=' && !isSpace(tag[i]) && tag[i] != '/' && tag[i] != '>') ++i;
    const std::string name = tag.substr(name0, i - name0);
    while (i < tag.size() && isSpace(tag[i])) ++i;
    if (i >= tag.size() || tag[i] != '=') return std::nullopt;  // end of tag (or not well formed)
    ++i;
    while (i < tag.size() && isSpace(tag[i])) ++i;
    if (i >= tag.size() || (tag[i] != '"' && tag[i] != '\'')) return std::nullopt;
    const char quote = tag[i++];
    const std::size_t value0 = i;
    while (i < tag.size() && tag[i] != quote) ++i;
    if (i >= tag.size()) return std::nullopt;
    if (name == key) return tag.substr(value0, i - value0);
    ++i;
  }
  return std::nullopt;
}

}  // namespace

std::string setAttributes(std::string xml, const std::string& tag, const std::string& name,
                          const std::vector<std::pair<std::string, std::string>>& attrs) {
  const std::regex elem("<" + tag + "\\b[^>]*\\bname=\"" + name + "\"[^>]*>");
  std::smatch m;
  if (!std::regex_search(xml, m, elem)) return xml;
  std::string e = m.str();
  for (const auto& [key, value] : attrs) {
    const std::regex attr("\\b" + key + "=\"[^\"]*\"");
    if (std::regex_search(e, attr)) {
      e = std::regex_replace(e, attr, key + "=\"" + value + "\"", std::regex_constants::format_first_only);
    } else {
      e.insert(e.size() - (e[e.size() - 2] == '/' ? 2 : 1), " " + key + "=\"" + value + "\"");
    }
  }
  return xml.replace(static_cast<std::size_t>(m.position()), static_cast<std::size_t>(m.length()), e);
}

namespace {

// Removes every <element> start tag (with its content and end tag) for which
// `drop` is true; a removed element alone on its line takes the line with it.
template <class Drop>
std::string removeElements(const std::string& xml, const std::string& element, Drop drop) {
  std::string out;
  out.reserve(xml.size());
  std::size_t copied = 0;
  for (const StartTag& t : startTags(xml, element)) {
    if (t.begin < copied) continue;  // inside an element already removed
    if (!drop(xml.substr(t.begin, t.end - t.begin))) continue;
    std::size_t begin = t.begin;
    std::size_t end = t.end;
    if (!t.self_closing) {
      const std::size_t close = xml.find("</" + element, end);
      if (close == std::string::npos) continue;  // not well formed: leave it to MuJoCo's parser
      end = tagEnd(xml, close);
      if (end == std::string::npos) continue;
    }
    // Take the whole line when the element is alone on it, so the text stays tidy.
    std::size_t line0 = begin;
    while (line0 > copied && (xml[line0 - 1] == ' ' || xml[line0 - 1] == '\t')) --line0;
    std::size_t line1 = end;
    while (line1 < xml.size() && (xml[line1] == ' ' || xml[line1] == '\t' || xml[line1] == '\r')) ++line1;
    if ((line0 == 0 || xml[line0 - 1] == '\n') && line1 < xml.size() && xml[line1] == '\n') {
      begin = line0;
      end = line1 + 1;
    }
    out.append(xml, copied, begin - copied);
    copied = end;
  }
  out.append(xml, copied, std::string::npos);
  return out;
}

}  // namespace

std::string removeGeoms(const std::string& xml, const std::set<std::string>& names, std::set<std::string>* removed) {
  return removeElements(xml, "geom", [&](const std::string& tag) {
    const auto name = attribute(tag, "name");
    if (!name || names.count(*name) == 0) return false;
    if (removed) removed->insert(*name);
    return true;
  });
}

std::string removeTextures(const std::string& xml) {
  std::string out = removeElements(xml, "texture", [](const std::string&) { return true; });
  // The materials' texture="..." attributes (with the space before them).
  std::string result;
  result.reserve(out.size());
  std::size_t copied = 0;
  const std::regex attr("\\s+texture\\s*=\\s*(\"[^\"]*\"|'[^']*')");
  for (const StartTag& t : startTags(out, "material")) {
    const std::string tag = out.substr(t.begin, t.end - t.begin);
    if (!attribute(tag, "texture")) continue;
    result.append(out, copied, t.begin - copied);
    result += std::regex_replace(tag, attr, "", std::regex_constants::format_first_only);
    copied = t.end;
  }
  result.append(out, copied, std::string::npos);
  return result;
}

std::vector<std::string> includedFiles(const std::string& xml) {
  std::vector<std::string> files;
  for (const StartTag& t : startTags(xml, "include")) {
    if (auto f = attribute(xml.substr(t.begin, t.end - t.begin), "file")) files.push_back(*f);
  }
  return files;
}

}  // namespace rmpcatch::sim
