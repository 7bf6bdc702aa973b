#include "design/tooth_number.h"

#include <algorithm>
#include <array>
#include <cassert>
#include <string_view>
#include <vector>

namespace vp {

namespace {

bool isAsciiAlnum(char c) {
    return (c >= '0' && c <= '9') || (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z');
}

bool isDigits(std::string_view s) {
    return !s.empty() &&
           std::all_of(s.begin(), s.end(), [](char c) { return c >= '0' && c <= '9'; });
}

struct Word {
    std::string lower;          ///< the word in lower case
    size_t begin = 0, end = 0;  ///< where it stands in the name
};

std::vector<Word> wordsOf(const std::string& name) {
    std::vector<Word> words;
    for (size_t k = 0; k < name.size();) {
        if (!isAsciiAlnum(name[k])) {
            ++k;
            continue;
        }
        Word w;
        w.begin = k;
        while (k < name.size() && isAsciiAlnum(name[k])) {
            const char c = name[k++];
            w.lower += (c >= 'A' && c <= 'Z') ? char(c - 'A' + 'a') : c;
        }
        w.end = k;
        words.push_back(std::move(w));
    }
    return words;
}

// The name without its folders and its last extension (one that has a letter: `.stl`).
std::string baseName(const std::string& path) {
    const size_t slash = path.find_last_of("/\\");
    std::string name = slash == std::string::npos ? path : path.substr(slash + 1);
    const size_t dot = name.rfind('.');
    if (dot != std::string::npos && dot > 0 &&
        std::any_of(name.begin() + long(dot) + 1, name.end(),
                    [](char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z'); }))
        name.resize(dot);
    return name;
}

// Part of the name as a message may quote it: printable ASCII kept, any other byte '?'.
std::string quote(const std::string& name, size_t begin, size_t end) {
    std::string text = name.substr(begin, end - begin);
    for (char& c : text)
        if (c < 0x20 || c > 0x7e) c = '?';
    return text;
}

// Words before a bare two-digit number that say it counts something else.
bool namesAnotherCount(std::string_view word) {
    static constexpr std::array<std::string_view, 11> kWords = {
        "tooth", "teeth", "patient", "p",      "case",     "id",
        "no",    "nr",    "subject", "sample", "universal"};
    return std::find(kWords.begin(), kWords.end(), word) != kWords.end();
}

struct Clue {
    std::string text;  ///< as the name spells it
    int fdiTooth = 0;  ///< 0: the clue names no permanent tooth
};

// The FDI number two digits spell, 0 when they are no permanent tooth.
int fdiOf(std::string_view digits) {
    if (digits.size() != 2 || !isDigits(digits)) return 0;
    const int number = (digits[0] - '0') * 10 + (digits[1] - '0');
    return isPermanentFdiTooth(number) ? number : 0;
}

// Forms 1-3 of the header, at word k; `used` is set to the number of words the clue takes.
std::optional<Clue> explicitClue(const std::string& name, const std::vector<Word>& words, size_t k,
                                 size_t& used) {
    const std::string& w = words[k].lower;
    used = 1;
    const auto clue = [&](size_t last, int fdiTooth) {
        return Clue{quote(name, words[k].begin, words[last].end), fdiTooth};
    };
    if (w.rfind("fdi", 0) == 0) {
        const std::string_view rest = std::string_view(w).substr(3);
        if (isDigits(rest)) return clue(k, fdiOf(rest));
        if (rest.empty() && k + 1 < words.size() && isDigits(words[k + 1].lower)) {
            used = 2;
            return clue(k + 1, fdiOf(words[k + 1].lower));
        }
        return std::nullopt;
    }
    if (w.rfind("tooth", 0) == 0 && isDigits(std::string_view(w).substr(5)))
        return clue(k, fdiOf(std::string_view(w).substr(5)));
    if (w.size() >= 3 && (w[0] == 'u' || w[0] == 'l') && (w[1] == 'r' || w[1] == 'l') &&
        isDigits(std::string_view(w).substr(2))) {
        const int quadrant = w[0] == 'u' ? (w[1] == 'r' ? 1 : 2) : (w[1] == 'l' ? 3 : 4);
        const bool oneTooth = w.size() == 3 && w[2] >= '1' && w[2] <= '8';
        return clue(k, oneTooth ? 10 * quadrant + (w[2] - '0') : 0);
    }
    return std::nullopt;
}

// Form 4 of the header at word k.
std::optional<Clue> bareClue(const std::string& name, const std::vector<Word>& words, size_t k) {
    const Word& w = words[k];
    if (w.lower.size() != 2 || !isDigits(w.lower)) return std::nullopt;
    if (k > 0 && (isDigits(words[k - 1].lower) || namesAnotherCount(words[k - 1].lower)))
        return std::nullopt;
    if (k + 1 < words.size() && isDigits(words[k + 1].lower)) return std::nullopt;
    const int fdiTooth = fdiOf(w.lower);
    if (fdiTooth == 0) return std::nullopt;
    return Clue{quote(name, w.begin, w.end), fdiTooth};
}

}  // namespace

bool isPermanentFdiTooth(int fdiTooth) {
    const int quadrant = fdiTooth / 10, tooth = fdiTooth % 10;
    return fdiTooth > 0 && quadrant >= 1 && quadrant <= 4 && tooth >= 1 && tooth <= 8;
}

bool isIncisor(int fdiTooth) {
    assert(isPermanentFdiTooth(fdiTooth));
    return fdiTooth % 10 <= 2;
}

std::string permanentToothName(int fdiTooth) {
    assert(isPermanentFdiTooth(fdiTooth));
    static constexpr std::array<const char*, 4> kQuadrants = {"upper right", "upper left",
                                                              "lower left", "lower right"};
    static constexpr std::array<const char*, 8> kTeeth = {
        "central incisor", "lateral incisor", "canine",       "first premolar",
        "second premolar", "first molar",     "second molar", "third molar"};
    return std::string(kQuadrants[fdiTooth / 10 - 1]) + " " + kTeeth[fdiTooth % 10 - 1];
}

FileNameTooth toothFromFileName(const std::string& fileName) {
    const std::string name = baseName(fileName);
    const std::vector<Word> words = wordsOf(name);
    std::vector<Clue> clues;
    for (size_t k = 0; k < words.size();) {
        size_t used = 1;
        std::optional<Clue> clue = explicitClue(name, words, k, used);
        if (!clue) clue = bareClue(name, words, k);
        if (clue) clues.push_back(std::move(*clue));
        k += used;
    }
    FileNameTooth out;
    if (clues.empty()) return out;
    for (const Clue& c : clues)
        if (c.fdiTooth == 0) {
            out.problem = c.text + " is no permanent FDI tooth (quadrant 1-4, tooth 1-8)";
            return out;
        }
    for (const Clue& c : clues)
        if (c.fdiTooth != clues.front().fdiTooth) {
            out.problem = "the name gives two teeth: " + clues.front().text + " is " +
                          std::to_string(clues.front().fdiTooth) + ", " + c.text + " is " +
                          std::to_string(c.fdiTooth);
            return out;
        }
    out.fdiTooth = clues.front().fdiTooth;
    out.clue = clues.front().text;
    return out;
}

}  // namespace vp
