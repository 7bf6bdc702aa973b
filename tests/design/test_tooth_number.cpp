// The tooth number read from a scan's file name: each form of design/tooth_number.h, the
// bundled scans, and the names that must not be read as a tooth.

#include "design/tooth_number.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

namespace vp {
namespace {

std::optional<int> toothOf(const std::string& name) {
    return toothFromFileName(name).fdiTooth;
}

TEST(ToothNumber, PermanentTeethAreQuadrantOneToFourToothOneToEight) {
    int count = 0;
    for (int n = -100; n <= 100; ++n) count += isPermanentFdiTooth(n);
    EXPECT_EQ(count, 32);
    for (int n : {11, 18, 21, 28, 31, 38, 41, 48}) EXPECT_TRUE(isPermanentFdiTooth(n)) << n;
    for (int n : {0, 1, 8, 10, 19, 20, 49, 51, 55, 85, 111, -11})
        EXPECT_FALSE(isPermanentFdiTooth(n)) << n;
    EXPECT_TRUE(isIncisor(11));
    EXPECT_TRUE(isIncisor(42));
    EXPECT_FALSE(isIncisor(13));
    EXPECT_FALSE(isIncisor(36));
    EXPECT_EQ(permanentToothName(21), "upper left central incisor");
    EXPECT_EQ(permanentToothName(12), "upper right lateral incisor");
    EXPECT_EQ(permanentToothName(33), "lower left canine");
    EXPECT_EQ(permanentToothName(48), "lower right third molar");
}

TEST(ToothNumber, BundledScansGiveTheirTooth) {
    EXPECT_EQ(toothOf("incisor_cbct_openfulljaw_p26_fdi21.stl"), 21);
    EXPECT_EQ(toothOf("incisor_cbct_openfulljaw_p26_fdi11.stl"), 11);
    EXPECT_EQ(toothOf("incisor_crown_opensurface_openfulljaw_p26_fdi11.stl"), 11);
    EXPECT_EQ(toothOf("incisor_dense456k_fdi11.stl"), 11);
    const FileNameTooth t =
        toothFromFileName(VP_DATA_DIR "/incisor_cbct_openfulljaw_p26_fdi21.stl");
    EXPECT_EQ(t.clue, "fdi21");
    EXPECT_TRUE(t.problem.empty());
    // Every scan in data/ names its tooth.
    for (const auto& entry : std::filesystem::directory_iterator(VP_DATA_DIR)) {
        if (entry.path().extension() == ".stl") {
            EXPECT_TRUE(toothOf(entry.path().string())) << entry.path();
        }
    }
}

TEST(ToothNumber, FdiWordJoinedOrSeparated) {
    EXPECT_EQ(toothOf("fdi21.stl"), 21);
    EXPECT_EQ(toothOf("scan_FDI_21.ply"), 21);
    EXPECT_EQ(toothOf("scan-fdi-22.obj"), 22);
    EXPECT_EQ(toothOf("Fdi 41 lower.stl"), 41);
    EXPECT_EQ(toothFromFileName("scan_FDI_21.ply").clue, "FDI_21");
}

TEST(ToothNumber, ToothWordJoinedToTwoDigits) {
    EXPECT_EQ(toothOf("tooth21.stl"), 21);
    EXPECT_EQ(toothOf("Tooth12_crown.stl"), 12);
}

TEST(ToothNumber, DelimitedTwoDigitNumber) {
    EXPECT_EQ(toothOf("scan_21_crown.stl"), 21);
    EXPECT_EQ(toothOf("incisor-21.stl"), 21);
    EXPECT_EQ(toothOf("21.stl"), 21);
    EXPECT_EQ(toothOf("/data/patient/jones 31 prep.stl"), 31);
    EXPECT_EQ(toothFromFileName("incisor-21.stl").clue, "21");
}

TEST(ToothNumber, PalmerQuadrantInitials) {
    EXPECT_EQ(toothOf("crown_UR1.stl"), 11);
    EXPECT_EQ(toothOf("crown_UL1.stl"), 21);
    EXPECT_EQ(toothOf("crown_LL1.stl"), 31);
    EXPECT_EQ(toothOf("crown_LR1.stl"), 41);
    EXPECT_EQ(toothOf("ul2-prep.stl"), 22);
    EXPECT_EQ(toothOf("UR3.stl"), 13);
    EXPECT_EQ(toothOf("LR8.stl"), 48);
    EXPECT_EQ(toothOf("LL6.stl"), 36);
}

TEST(ToothNumber, AgreeingCluesGiveTheirTooth) {
    EXPECT_EQ(toothOf("UL1_fdi21.stl"), 21);
    EXPECT_EQ(toothOf("fdi21_21.stl"), 21);
}

TEST(ToothNumber, NamesWithoutAClueGiveNoToothAndNoProblem) {
    for (const char* name : {"scan.stl",
                             "incisor_cbct_openfulljaw_p26.stl",
                             "openfulljaw_p26_maxilla.stl",
                             "screen_1280x800.stl",
                             "incisor_dense456k.stl",
                             "v2.stl",
                             "scan_05_.stl",
                             "scan_99.stl",
                             "scan_10.stl",
                             "scan_19.stl",
                             "scan_2023-05-11.stl",
                             "11.05.2023 scan.stl",
                             "release_1.21.3.stl",
                             "patient_26_scan.stl",
                             "p_26.stl",
                             "case-12.stl",
                             "tooth_8.stl",
                             "tooth_21.stl",
                             "id 11.stl",
                             "fdisk.stl",
                             "fdi.stl",
                             "upper.stl",
                             "lr.stl",
                             "",
                             "/data/fdi21/scan.stl",
                             "scan.fdi21"}) {
        const FileNameTooth t = toothFromFileName(name);
        EXPECT_FALSE(t.fdiTooth) << name << " read as " << *t.fdiTooth;
        EXPECT_EQ(t.problem, "") << name;
    }
}

TEST(ToothNumber, ExplicitCluesThatAreNoPermanentToothSayWhy) {
    for (const auto& [name, clue] :
         {std::pair("fdi19.stl", "fdi19"), std::pair("fdi51.stl", "fdi51"),
          std::pair("fdi_5.stl", "fdi_5"), std::pair("FDI-123.stl", "FDI-123"),
          std::pair("tooth8.stl", "tooth8"), std::pair("tooth90.stl", "tooth90"),
          std::pair("crown_UR9.stl", "UR9"), std::pair("crown_UL0.stl", "UL0"),
          std::pair("LR12.stl", "LR12")}) {
        const FileNameTooth t = toothFromFileName(name);
        EXPECT_FALSE(t.fdiTooth) << name;
        EXPECT_EQ(t.problem,
                  std::string(clue) + " is no permanent FDI tooth (quadrant 1-4, tooth 1-8)")
            << name;
    }
    // A bad clue beside a good one: no tooth either.
    EXPECT_FALSE(toothOf("fdi21_UR9.stl"));
}

TEST(ToothNumber, DisagreeingCluesGiveNoToothAndNameBoth) {
    const FileNameTooth t = toothFromFileName("fdi21_UR1.stl");
    EXPECT_FALSE(t.fdiTooth);
    EXPECT_EQ(t.problem, "the name gives two teeth: fdi21 is 21, UR1 is 11");
    EXPECT_FALSE(toothOf("scan_11_to_21.stl"));
}

TEST(ToothNumber, MessagesQuoteNoRawBytes) {
    const FileNameTooth t = toothFromFileName(
        "fdi\xff\x01"
        "19.stl");
    EXPECT_EQ(t.problem, "fdi??19 is no permanent FDI tooth (quadrant 1-4, tooth 1-8)");
    EXPECT_EQ(toothFromFileName("scan\xc3\xa9_fdi21.stl").fdiTooth, 21);
}

}  // namespace
}  // namespace vp
