#include "erosim/core/html.hpp"

#include <regex>

namespace erosim::core {

std::string html_escape(std::string_view s) {
  std::string out;
  out.reserve(s.size());
  for (char c : s) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&#39;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

std::string inline_svg(std::string_view svg_text, std::string_view id_prefix, std::string_view css_class,
                       std::string_view title) {
  const std::string svg(svg_text);
  const auto start = svg.find("<svg");
  if (start == std::string::npos) return {};
  std::string s = svg.substr(start);
  const std::string p(id_prefix);
  // ids and the references to them, in either quote style
  static const std::regex id_attr(R"re(\bid=(["'])([^"']+)\1)re");
  static const std::regex href_attr(R"re(\bhref=(["'])#([^"']+)\1)re");
  static const std::regex url_ref(R"re(url\(#([^)]+)\))re");
  s = std::regex_replace(s, id_attr, "id=$1" + p + "$2$1");
  s = std::regex_replace(s, href_attr, "href=$1#" + p + "$2$1");
  s = std::regex_replace(s, url_ref, "url(#" + p + "$1)");
  // no scripts, no event handlers (gnuplot's `mouse` option adds them; a page needs none)
  static const std::regex script(R"re(<script[\s\S]*?</script>)re", std::regex::icase);
  static const std::regex handler(R"re(\son[a-z]+=(["'])[^"']*\1)re", std::regex::icase);
  s = std::regex_replace(s, script, "");
  s = std::regex_replace(s, handler, "");
  // the root element: a class for the page's style and a name for screen readers
  const std::string attrs =
      " class=\"" + html_escape(css_class) + "\" role=\"img\" aria-label=\"" + html_escape(title) + "\"";
  s.insert(4, attrs);
  static const std::regex gp_title(R"re(<title>Gnuplot</title>)re");
  s = std::regex_replace(s, gp_title, "<title>" + html_escape(title) + "</title>",
                         std::regex_constants::format_first_only);
  return s;
}

}  // namespace erosim::core
