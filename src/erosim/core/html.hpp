#pragma once
// Pieces of the self-contained HTML report (issue 19): text escaping, and a gnuplot SVG made fit
// to sit inline in a page beside other plots.
#include <string>
#include <string_view>

namespace erosim::core {

/// `s` as HTML text or attribute value: & < > " ' escaped.
std::string html_escape(std::string_view s);

/// An SVG document made fit for an HTML page: the XML prolog and doctype dropped, every id (and
/// every reference to one: href="#id", url(#id)) prefixed with `id_prefix`, so that several gnuplot
/// plots - which all name their symbols gpPt0, gpDot, ... - keep their own definitions, and the
/// root <svg> given `css_class` and the accessible name `title`. Scripts and event handlers are
/// removed: the report must read without JavaScript. Empty when `svg` has no <svg> element.
std::string inline_svg(std::string_view svg, std::string_view id_prefix, std::string_view css_class,
                       std::string_view title);

}  // namespace erosim::core
