// The load channels of a history (docs/SCENE.md, "Load channels"): `history.control` and the
// channel maps of the segments (ramp `to`, cycle `amplitude`/`mean`/`phase`, table entries and
// the columns of a history file).
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "torslip/input/scene.hpp"
#include "yaml_reader.hpp"

namespace torslip::input {

// What a channel map's keys mean under the history's control, and the normal load P may take.
struct ChannelNames {
  std::string torsion = "M";         // M | twist
  std::string x = "Fx", y = "Fy";    // Fx | dx, Fy | dy
  std::optional<double> hertz_load;  // contact.hertz.P or contact.profile.P; none on regions
  // The channel index (0 torsion, 1 + Side) of a key, or -1 when it is not a channel here.
  int index(const std::string& key) const;
};

// Every word a channel map may hold, whatever the control.
const std::vector<std::string>& channel_words();

// `history.control`: a word (moment | twist) or the map {torsion, x, y}.
void read_control(const Reader& r, const Node& n, const std::string& key, HistoryConfig& history);
ChannelNames channel_names(const HistoryConfig& history, const ContactConfig& contact);

// What a channel map holds: the torsion channel (if named) and the others.
struct ChannelEntry {
  std::optional<double> torsion;
  SideValues sides;
};
// Kind of map, for the checks on P: a value it reaches, a cycle's amplitude or its phase.
enum class ChannelRole { value, amplitude, phase };
// A number (the torsion channel) or a map of channels.
ChannelEntry read_channels(const Reader& r, const Node& n, const std::string& key, const ChannelNames& names,
                           ChannelRole role);

// A cycle's amplitude, mean and phase maps: the torsion channel is driven where amplitude or
// mean names it.
void read_cycle_channels(const Reader& r, const Map& m, const ChannelNames& names, SegmentConfig& s);
// Whether any segment takes the normal load P away from P0 (the contact's load).
bool changes_load(const std::vector<SegmentConfig>& segments, double P0);
// The normal load of a load-driven contact (contact.hertz.P or contact.profile.P); none on regions.
std::optional<double> contact_load(const ContactConfig& contact);
// Whether any segment gives the x or y channel a value other than 0.
bool names_tangential(const std::vector<SegmentConfig>& segments);

// A `file` segment's `columns: {channel: column name}`, with the rows of the CSV history file.
void read_file_columns(const Reader& r, const Node& columns, const std::string& key, const Node& path_node,
                       const std::string& path_key, const ChannelNames& names, SegmentConfig& s);

}  // namespace torslip::input
