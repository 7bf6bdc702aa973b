#pragma once
// The tooth a scan shows, as a two-digit FDI number (ISO 3950: quadrant, then tooth counted
// from the midline), and how it is read from the scan's file name. The tooth decides which
// side the mesial view looks from, and the report and the project carry it, so a name is read
// only where it cannot mean another tooth; otherwise the dentist is asked.
//
// How a file name is read:
// - Only the file's own name counts, not its folders; the last extension (`.stl`) is dropped.
//   The name is cut into words at every character that is not an ASCII letter or digit (`_`,
//   `-`, `.`, spaces, any other byte); letters compare without case.
// - Clues, in the name's words:
//   1. `fdi` and two digits, joined or as the next word: `fdi21`, `FDI_21`, `fdi-21`.
//   2. `tooth` joined to two digits: `tooth21`.
//   3. Palmer notation written with the quadrant's initials, one word: `UR1` … `UR8` are
//      11 … 18 (upper right), `UL` 21 … 28, `LL` 31 … 38 (lower left), `LR` 41 … 48.
//   4. A word of exactly two digits (`_21_`, `-21.`, `21.stl`) whose neighbouring words are
//      not numbers as well (the 11 of a date 2023-05-11 or a version 1.11.2 is no tooth) and
//      whose preceding word does not name another count: `tooth`, `teeth`, `patient`, `p`,
//      `case`, `id`, `no`, `nr`, `subject`, `sample`, `universal`. (`tooth_21` is how
//      Open-Full-Jaw names its teeth, in Universal numbering, where 21 is FDI 34.)
// - A clue must be a permanent tooth: quadrant 1–4, tooth 1–8. An explicit clue (forms 1–3)
//   that is not (`fdi19`, the deciduous `fdi51`, `UR9`) gives no tooth and says why; a bare
//   two-digit word that is not a tooth (`_05_`, `_99_`) is simply no clue.
// - Every clue must give the same tooth; clues that disagree give none, naming them.
// - Universal numbering (1–32) is never read: its numbers 11–32 are FDI numbers of other teeth
//   (Universal 8 is FDI 11, Universal 21 is FDI 34), so a number alone cannot tell which is
//   meant; nor are bare Palmer digits 1–8 without their quadrant. Words that merely contain
//   digits (`p26`, `1280x800`, `v2`, `dense456k`) are no clues.

#include <optional>
#include <string>

namespace vp {

/// A permanent tooth in FDI notation: quadrant 1 (upper right), 2 (upper left), 3 (lower left)
/// or 4 (lower right), tooth 1 (central incisor) to 8 (third molar).
bool isPermanentFdiTooth(int fdiTooth);
/// A central or lateral incisor (tooth 1 or 2 of its quadrant). \pre isPermanentFdiTooth.
bool isIncisor(int fdiTooth);
/// The tooth in words, e.g. "upper left central incisor". \pre isPermanentFdiTooth.
std::string permanentToothName(int fdiTooth);

/// What a file name says about the tooth.
struct FileNameTooth {
    std::optional<int> fdiTooth;  ///< the tooth, when the clues give exactly one
    std::string clue;             ///< the part of the name it was read from, e.g. "FDI_21"
    /// Why clues in the name gave no tooth (a number that is no permanent tooth, clues that
    /// disagree); empty when a tooth was read or the name has no clue at all.
    std::string problem;
};

/// Reads the tooth from a file name or path by the rules above. The clue and the problem
/// quote the name's words only, any byte that is not printable ASCII shown as '?'.
FileNameTooth toothFromFileName(const std::string& fileName);

}  // namespace vp
