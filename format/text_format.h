// text_format.h: readers and writers of the line-based text formats of spec section 9:
// genome, state dump and inject schedule. '#' starts a comment; tokens are separated by
// whitespace. A reader accepts a file only whole: anything malformed throws FormatError with
// "FILE:LINE: what was expected" and nothing is returned. The tokens come from
// common/tokenizer.h, so a binary file is rejected at its first control byte.
#ifndef CODI_FORMAT_TEXT_FORMAT_H_
#define CODI_FORMAT_TEXT_FORMAT_H_

#include <map>
#include <string>
#include <vector>

#include "common/input_error.h"
#include "format/cell.h"
#include "format/genome.h"

namespace codi {

using FormatError = InputError;

// A machine state: every cell's word in index order.
struct StateDump {
  Size size;
  std::vector<CellWord> cells;
};

// Inject schedule: signaling step (from 0 after growth) -> cells injected at that step.
struct InjectSchedule {
  Size size;
  std::map<int, std::vector<int>> steps;
};

// Clamp list (the project's addition to spec section 9): cells whose clamp bit is set through
// the signaling steps.
struct ClampList {
  Size size;
  std::vector<int> cells;
};

// `name` is the file name used in messages.
Genome ParseGenome(const std::string& text, const std::string& name);
StateDump ParseStateDump(const std::string& text, const std::string& name);
InjectSchedule ParseInjectSchedule(const std::string& text, const std::string& name);
ClampList ParseClampList(const std::string& text, const std::string& name);

std::string FormatGenome(const Genome& genome);
std::string FormatStateDump(const StateDump& dump);
std::string FormatInjectSchedule(const InjectSchedule& schedule);
std::string FormatClampList(const ClampList& clamp);

// Whole-file reading (common/files.h); a missing or unreadable file throws FormatError naming it.
Genome ReadGenomeFile(const std::string& path);
StateDump ReadStateDumpFile(const std::string& path);
InjectSchedule ReadInjectFile(const std::string& path);
ClampList ReadClampFile(const std::string& path);

}  // namespace codi

#endif  // CODI_FORMAT_TEXT_FORMAT_H_
