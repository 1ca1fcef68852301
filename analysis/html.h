#pragma once
// HTML for the report: escaping, and our own Markdown (tables, headings, paragraphs)
// turned into HTML, so a table written once as Markdown is shown in both places.
#include <string>

namespace modescope {

// Text shown as text between tags: <, > and & escaped (not for attribute values).
std::string EscapeHtml(const std::string& text);

// The Markdown modescope writes: "| a | b |" rows become a table (the "|---|" rule dropped),
// "## X" an <h3>, other non-empty lines paragraphs; "# X" (a document title) is dropped.
std::string MarkdownToHtml(const std::string& markdown);

}  // namespace modescope
