// Colour detection tables as text files: which colour each of the eight
// channels stands for, the colour a picture shows the channel in, and its
// Cr/Cb boxes over ranges of Y (data/camera/field_colours.cdt is the field's).
//
// The format, one record a line, '#' starts a comment:
//   channel INDEX NAME R G B
//       names channel INDEX (0..7) and the colour that shows its pixels;
//   box INDEX Y_MIN Y_MAX CR_MIN CR_MAX CB_MIN CB_MAX
//       sets the channel's box (bounds inclusive, 0..255) in every Y segment
//       (Y / 8, see cdt.h) that the range Y_MIN..Y_MAX touches; a later box
//       for the same segment replaces an earlier one.
// A channel no box names stays empty. Bad input throws ParseError naming
// file:line.
#pragma once

#include <array>
#include <cstdint>
#include <string>

#include "camera/cdt.h"
#include "camera/image.h"
#include "camera/scene.h"

namespace camera {

struct CdtColours {
    CdtTable table;
    std::array<std::string, CDT_CHANNELS> name;  // empty for a channel never named
    std::array<Rgb, CDT_CHANNELS> display{};     // black for a channel never named

    // The channel named `channel_name`, or -1.
    int Find(const std::string& channel_name) const;
};

// Parses a table file's text; `file` names it in errors.
CdtColours ParseCdtTable(const std::string& text, const std::string& file);
// Reads and parses a table file.
CdtColours LoadCdtTable(const std::string& path);

}  // namespace camera
