// The C64x emulation (perception/dm642/c64x.h) on hand-worked vectors.
// Every expected value below was worked out by hand from the instruction's
// description in SPRU732 and is written literally; the comment says which
// corner it probes. Bytes b3..b0 and halves hi:lo are written most
// significant first, as the hex literal reads.
#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

#include "uavtb/perception/dm642/c64x.h"

namespace {

struct Case {
  uint32_t a, b, want;
  const char* why;
};

using Op = uint32_t (*)(uint32_t, uint32_t);

void Check(Op op, const std::vector<Case>& cases) {
  ASSERT_GE(cases.size(), 5u);
  for (const Case& c : cases) {
    EXPECT_EQ(op(c.a, c.b), c.want) << c.why << ": a = 0x" << std::hex << c.a << ", b = 0x" << c.b;
  }
}

struct SCase {
  int32_t a, b, want;
  const char* why;
};

template <typename F>
void CheckSigned(F op, const std::vector<SCase>& cases) {
  ASSERT_GE(cases.size(), 5u);
  for (const SCase& c : cases) {
    EXPECT_EQ(op(c.a, c.b), c.want) << c.why << ": a = " << c.a << ", b = " << c.b;
  }
}

constexpr int64_t kL40Max = 0x7FFFFFFFFF;
constexpr int64_t kL40Min = -kL40Max - 1;

TEST(C64xBytes, Add4WrapsEachByteWithoutCarry) {
  Check(_add4, {{0x01020304, 0x10203040, 0x11223344, "no byte carries"},
                {0x000000FF, 0x00000001, 0x00000000, "b0 wraps, nothing carries into b1"},
                {0xFFFFFFFF, 0x01010101, 0x00000000, "every byte wraps"},
                {0x80808080, 0x80808080, 0x00000000, "0x80 + 0x80 = 0x100 -> 0"},
                {0x7F00FF01, 0x0100FF01, 0x8000FE02, "0x7F+1 = 0x80; 0xFF+0xFF = 0x1FE -> FE"}});
}

TEST(C64xBytes, Sub4WrapsEachByteWithoutBorrow) {
  Check(_sub4, {{0x11223344, 0x01020304, 0x10203040, "no borrows"},
                {0x00000000, 0x00000001, 0x000000FF, "b0 wraps, no borrow from b1"},
                {0x00000000, 0x01010101, 0xFFFFFFFF, "every byte wraps"},
                {0x80000000, 0x01000000, 0x7F000000, "0x80 - 1 = 0x7F"},
                {0x01FF0010, 0x02FE0020, 0xFF0100F0, "1-2 -> FF; FF-FE = 1; 0x10-0x20 -> F0"}});
}

TEST(C64xBytes, Saddu4ClampsAt255) {
  Check(_saddu4, {{0x01020304, 0x10203040, 0x11223344, "no byte reaches 256"},
                  {0x000000FF, 0x00000001, 0x000000FF, "255 + 1 clamps, nothing carries"},
                  {0xFFFFFFFF, 0xFFFFFFFF, 0xFFFFFFFF, "510 clamps in every byte"},
                  {0x7F804001, 0x80804002, 0xFFFF8003, "0x7F+0x80 = FF exact; 0x80+0x80 clamps"},
                  {0x00FF00FF, 0x01010101, 0x01FF01FF, "alternate bytes clamp"}});
}

TEST(C64xBytes, Subabs4IsExactAbsoluteDifference) {
  Check(_subabs4, {{0x10203040, 0x01020304, 0x0F1E2D3C, "a > b in every byte"},
                   {0x01020304, 0x10203040, 0x0F1E2D3C, "a < b: the same, |.|"},
                   {0x00FF00FF, 0xFF00FF00, 0xFFFFFFFF, "full-range 255 differences"},
                   {0x7F80017E, 0x807F7E01, 0x01017D7D, "unsigned across 0x7F/0x80"},
                   {0x12345678, 0x12345678, 0x00000000, "equal words"}});
}

TEST(C64xBytes, Avgu4RoundsUpIn9Bits) {
  Check(_avgu4, {{0x00000001, 0x00000000, 0x00000001, "(1 + 0 + 1) >> 1 = 1: rounds up"},
                 {0xFFFFFFFF, 0xFFFFFFFF, 0xFFFFFFFF, "(255 + 255 + 1) >> 1 = 255: no overflow"},
                 {0xFF00FF00, 0x00FF00FF, 0x80808080, "(255 + 0 + 1) >> 1 = 128"},
                 {0x02040608, 0x04080C10, 0x0306090C, "even sums, exact"},
                 {0x01030507, 0x00000000, 0x01020304, "odd values halve upwards"}});
}

TEST(C64xHalves, Avg2RoundsTiesTowardPlusInfinity) {
  Check(_avg2, {{0x00010000, 0x00000000, 0x00010000, "hi: (1 + 0 + 1) >> 1 = 1"},
                {0xFFFF0000, 0x00000000, 0x00000000, "hi: (-1 + 0 + 1) >> 1 = 0: -0.5 -> 0"},
                {0x7FFF7FFF, 0x7FFF7FFF, 0x7FFF7FFF, "17-bit sum: no overflow"},
                {0x80008000, 0x80008000, 0x80008000, "-32768 stays"},
                {0x7FFF8000, 0x80007FFF, 0x00000000, "32767 + -32768 + 1 = 0"},
                {0xFFFD0003, 0x00000000, 0xFFFF0002, "hi: (-3 + 1) >> 1 = -1; lo: 4 >> 1 = 2"}});
}

TEST(C64xBytes, Minu4Maxu4AreUnsigned) {
  Check(_minu4, {{0x01FF7F80, 0x02FE807F, 0x01FE7F7F, "0x7F < 0x80 unsigned"},
                 {0x00000000, 0xFFFFFFFF, 0x00000000, "extremes"},
                 {0x12345678, 0x12345678, 0x12345678, "equal"},
                 {0x80FF0001, 0x7F00FF02, 0x7F000001, "mixed lanes"},
                 {0xFF00FF00, 0x00FF00FF, 0x00000000, "alternating"}});
  Check(_maxu4, {{0x01FF7F80, 0x02FE807F, 0x02FF8080, "0x80 > 0x7F unsigned"},
                 {0x00000000, 0xFFFFFFFF, 0xFFFFFFFF, "extremes"},
                 {0x12345678, 0x12345678, 0x12345678, "equal"},
                 {0x80FF0001, 0x7F00FF02, 0x80FFFF02, "mixed lanes"},
                 {0xFF00FF00, 0x00FF00FF, 0xFFFFFFFF, "alternating"}});
}

TEST(C64xHalves, Min2Max2AreSigned) {
  Check(_min2, {{0x7FFF8000, 0x80007FFF, 0x80008000, "-32768 < 32767"},
                {0xFFFF0001, 0x0000FFFF, 0xFFFFFFFF, "-1 < 0 and -1 < 1"},
                {0x00050003, 0x00030005, 0x00030003, "small positives"},
                {0x12345678, 0x12345678, 0x12345678, "equal"},
                {0x8000FFFF, 0x80010000, 0x8000FFFF, "-32768 < -32767; -1 < 0"}});
  Check(_max2, {{0x7FFF8000, 0x80007FFF, 0x7FFF7FFF, "32767 > -32768"},
                {0xFFFF0001, 0x0000FFFF, 0x00000001, "0 > -1 and 1 > -1"},
                {0x00050003, 0x00030005, 0x00050005, "small positives"},
                {0x12345678, 0x12345678, 0x12345678, "equal"},
                {0x8000FFFF, 0x80010000, 0x80010000, "-32767 > -32768; 0 > -1"}});
}

TEST(C64xBytes, Cmpgtu4GivesFourBitsAndXpnd4ExpandsThem) {
  Check(_cmpgtu4, {{0x01020304, 0x04030201, 0x3, "b1, b0 greater: bits 1, 0"},
                   {0x80000000, 0x7F000000, 0x8, "unsigned: 0x80 > 0x7F in b3"},
                   {0x12345678, 0x12345678, 0x0, "equal is not greater"},
                   {0xFFFFFFFF, 0x00000000, 0xF, "all four"},
                   {0x00FF00FF, 0x01FE01FE, 0x5, "b2, b0 (FF > FE), not b3, b1"}});
  const auto xpnd4 = [](uint32_t a, uint32_t) { return _xpnd4(a); };
  Check(xpnd4, {{0x0, 0, 0x00000000, "no bits"},
                {0xF, 0, 0xFFFFFFFF, "all bits"},
                {0x5, 0, 0x00FF00FF, "bits 2, 0 -> b2, b0"},
                {0xA, 0, 0xFF00FF00, "bits 3, 1 -> b3, b1"},
                {0x8, 0, 0xFF000000, "bit 3 -> b3"},
                {0xFFFFFFF1, 0, 0x000000FF, "bits 31..4 ignored"}});
}

TEST(C64xBytes, Bitc4CountsEachByte) {
  const auto bitc4 = [](uint32_t a, uint32_t) { return _bitc4(a); };
  Check(bitc4, {{0x00000000, 0, 0x00000000, "none set"},
                {0xFFFFFFFF, 0, 0x08080808, "8 per byte"},
                {0x01030710, 0, 0x01020301, "1, 2, 3, 1"},
                {0x80F0AA55, 0, 0x01040404, "1, 4, 4, 4"},
                {0x000000FF, 0, 0x00000008, "counts stay within their byte"}});
}

TEST(C64xBytes, Packl4Packh4TakeAlternateBytes) {
  Check(_packl4, {{0xA3A2A1A0, 0xB3B2B1B0, 0xA2A0B2B0, "b2(a) b0(a) b2(b) b0(b)"},
                  {0x000000FF, 0x00000000, 0x00FF0000, "b0(a) lands in b2"},
                  {0x00000000, 0x00FF00FF, 0x0000FFFF, "b2(b), b0(b) land in b1, b0"},
                  {0xFF00FF00, 0xFF00FF00, 0x00000000, "odd bytes dropped"},
                  {0x12345678, 0x9ABCDEF0, 0x3478BCF0, "mixed"}});
  Check(_packh4, {{0xA3A2A1A0, 0xB3B2B1B0, 0xA3A1B3B1, "b3(a) b1(a) b3(b) b1(b)"},
                  {0x000000FF, 0x00000000, 0x00000000, "even bytes dropped"},
                  {0xFF00FF00, 0x00000000, 0xFFFF0000, "b3(a), b1(a) land in b3, b2"},
                  {0x00000000, 0xFF00FF00, 0x0000FFFF, "b3(b), b1(b) land in b1, b0"},
                  {0x12345678, 0x9ABCDEF0, 0x12569ADE, "mixed"}});
}

TEST(C64xBytes, Spacku4SaturatesSignedHalvesToBytes) {
  Check(_spacku4, {{0x00FF0001, 0x00100020, 0xFF011020, "in range: 255, 1, 16, 32"},
                   {0x01000100, 0x00000000, 0xFFFF0000, "256 clamps to 255"},
                   {0xFFFF8000, 0x7FFF0080, 0x0000FF80, "-1, -32768 -> 0; 32767 -> 255"},
                   {0x00000000, 0x0000FFFF, 0x00000000, "lo(b) = -1 -> 0"},
                   {0x00800100, 0x00FEFF00, 0x80FFFE00, "128; 256 -> 255; 254; -256 -> 0"}});
}

TEST(C64xHalves, Add2Sub2WrapEachHalf) {
  Check(_add2, {{0x00010002, 0x00030004, 0x00040006, "no carries"},
                {0x0000FFFF, 0x00000001, 0x00000000, "lo wraps, nothing carries into hi"},
                {0x7FFF7FFF, 0x00010001, 0x80008000, "signed overflow wraps"},
                {0xFFFFFFFF, 0xFFFFFFFF, 0xFFFEFFFE, "-1 + -1 = -2 per half"},
                {0x8000FFFF, 0x80000001, 0x00000000, "both halves wrap to 0"}});
  Check(_sub2, {{0x00040006, 0x00030004, 0x00010002, "no borrows"},
                {0x00000000, 0x00000001, 0x0000FFFF, "lo wraps, no borrow from hi"},
                {0x80008000, 0x00010001, 0x7FFF7FFF, "signed underflow wraps"},
                {0x00000000, 0xFFFFFFFF, 0x00010001, "0 - -1 = 1"},
                {0x12345678, 0x12345678, 0x00000000, "equal"}});
}

TEST(C64xHalves, Sadd2ClampsEachSignedHalf) {
  Check(_sadd2, {{0x00010002, 0x00030004, 0x00040006, "in range"},
                 {0x7FFF0000, 0x00010000, 0x7FFF0000, "hi: 32767 + 1 clamps"},
                 {0x80000000, 0xFFFF0000, 0x80000000, "hi: -32768 + -1 clamps"},
                 {0x7FFF8000, 0x7FFF8000, 0x7FFF8000, "both directions at once"},
                 {0x0000FFFF, 0x00000001, 0x00000000, "-1 + 1 = 0: signed, no clamp"},
                 {0x40004000, 0x40004000, 0x7FFF7FFF, "16384 + 16384 = 32768 clamps"}});
}

TEST(C64xHalves, Shr2IsArithmeticWith16To31ActingAs15) {
  Check(_shr2, {{0x80007FFF, 1, 0xC0003FFF, "-32768 >> 1 = -16384; 32767 >> 1 = 16383"},
                {0x80007FFF, 15, 0xFFFF0000, "15: sign copies only"},
                {0x80007FFF, 16, 0xFFFF0000, "16 acts as 15"},
                {0x80007FFF, 31, 0xFFFF0000, "31 acts as 15"},
                {0x00100010, 32, 0x00100010, "5 LSBs: 32 is a shift of 0"},
                {0xFFF0FFF1, 2, 0xFFFCFFFC, "-16 >> 2 = -4; -15 >> 2 = floor(-3.75) = -4"}});
  Check(_shru2, {{0x80007FFF, 1, 0x40003FFF, "logical: 0x8000 >> 1 = 0x4000"},
                 {0xFFFFFFFF, 15, 0x00010001, "15 leaves the top bit"},
                 {0xFFFFFFFF, 16, 0x00000000, "16..31 give 0"},
                 {0xFFFFFFFF, 31, 0x00000000, "31 gives 0"},
                 {0x00100010, 36, 0x00010001, "5 LSBs: 36 is a shift of 4"}});
}

TEST(C64xWords, SaddSsubSaturateInt32) {
  CheckSigned(_sadd, {{1, 2, 3, "in range"},
                      {INT32_MAX, 1, INT32_MAX, "positive overflow"},
                      {INT32_MIN, -1, INT32_MIN, "negative overflow"},
                      {INT32_MAX, INT32_MIN, -1, "opposite extremes, in range"},
                      {-5, 3, -2, "signs"},
                      {0x40000000, 0x40000000, INT32_MAX, "2^30 + 2^30 = 2^31 overflows"}});
  CheckSigned(_ssub, {{3, 2, 1, "in range"},
                      {INT32_MIN, 1, INT32_MIN, "negative overflow"},
                      {INT32_MAX, -1, INT32_MAX, "positive overflow"},
                      {0, INT32_MIN, INT32_MAX, "0 - -2^31 = 2^31 overflows"},
                      {-1, INT32_MIN, INT32_MAX, "-1 - -2^31 = 2^31 - 1 exactly, no clamp"},
                      {INT32_MIN, INT32_MIN, 0, "equal extremes"}});
}

TEST(C64xWords, AbsSaturatesIntMin) {
  const auto abs = [](int32_t a, int32_t) { return _abs(a); };
  CheckSigned(abs, {{5, 0, 5, "positive"},
                    {-5, 0, 5, "negative"},
                    {0, 0, 0, "zero"},
                    {INT32_MIN, 0, INT32_MAX, "|-2^31| saturates"},
                    {INT32_MAX, 0, INT32_MAX, "largest"},
                    {-INT32_MAX, 0, INT32_MAX, "-(2^31 - 1) is exact"}});
}

TEST(C64xWords, SshlSaturatesAndUsesFiveBits) {
  const auto sshl = [](int32_t a, int32_t s) { return _sshl(a, static_cast<uint32_t>(s)); };
  CheckSigned(sshl, {{1, 4, 16, "in range"},
                     {1, 31, INT32_MAX, "1 << 31 overflows positive"},
                     {-1, 31, INT32_MIN, "-1 << 31 = -2^31 fits"},
                     {0x40000000, 1, INT32_MAX, "2^30 << 1 overflows"},
                     {-0x40000000, 1, INT32_MIN, "-2^30 << 1 = -2^31 fits"},
                     {-3, 30, INT32_MIN, "-3 * 2^30 overflows negative"},
                     {3, 33, 6, "5 LSBs: 33 is a shift of 1"},
                     {0, 31, 0, "zero never saturates"}});
}

TEST(C64xWords, NormCountsRedundantSignBits) {
  const auto norm = [](int32_t a, int32_t) { return static_cast<int32_t>(_norm(a)); };
  CheckSigned(norm, {{0, 0, 31, "_norm(0) = 31"},
                     {-1, 0, 31, "_norm(-1) = 31"},
                     {1, 0, 30, "1 << 30 is normalised"},
                     {INT32_MAX, 0, 0, "already normalised"},
                     {INT32_MIN, 0, 0, "already normalised"},
                     {0x8000, 0, 15, "0x8000 << 15 = 0x40000000"},
                     {-2, 0, 30, "-2 << 30 = -2^31"},
                     {-0x40000000, 0, 1, "-2^30 << 1 = -2^31"}});
}

TEST(C64xWords, LmbdFindsTheLeftmostBitEqualToTheLsbOfA) {
  Check(_lmbd, {{1, 0x00000000, 32, "no 1: 32"},
                {1, 0x00000001, 31, "1 in bit 0"},
                {1, 0x80000000, 0, "1 in bit 31"},
                {0, 0xFFFFFFFF, 32, "no 0: 32"},
                {0, 0x00000000, 0, "0 in bit 31"},
                {0, 0xFFFF0000, 16, "16 leading ones"},
                {3, 0x00010000, 15, "only bit 0 of a counts: leading zeros"},
                {2, 0xF0000000, 4, "bit 0 of a is 0: leading ones"}});
}

TEST(C64xMultiply, Mpy16x16Variants) {
  const auto mpy = [](uint32_t a, uint32_t b) { return static_cast<uint32_t>(_mpy(a, b)); };
  const auto mpyh = [](uint32_t a, uint32_t b) { return static_cast<uint32_t>(_mpyh(a, b)); };
  const auto mpyhl = [](uint32_t a, uint32_t b) { return static_cast<uint32_t>(_mpyhl(a, b)); };
  const auto mpylh = [](uint32_t a, uint32_t b) { return static_cast<uint32_t>(_mpylh(a, b)); };
  // -32768 * 32767 = -1073709056 = 0xC0008000; -15 = 0xFFFFFFF1; -2 = 0xFFFFFFFE.
  Check(mpy, {{0x00000003, 0x00000004, 12, "lo x lo"},
              {0x0000FFFF, 0x00000002, 0xFFFFFFFE, "lo is signed: -1 x 2"},
              {0x00008000, 0x00008000, 0x40000000, "-32768^2 = 2^30"},
              {0x00008000, 0x00007FFF, 0xC0008000, "-32768 x 32767"},
              {0x12340005, 0x5678FFFD, 0xFFFFFFF1, "hi ignored: 5 x -3"}});
  Check(mpyh, {{0x00030000, 0x00040000, 12, "hi x hi"},
               {0xFFFF1234, 0x00025678, 0xFFFFFFFE, "-1 x 2, lo ignored"},
               {0x80000000, 0x80000000, 0x40000000, "-32768^2"},
               {0x80000000, 0x7FFF0000, 0xC0008000, "-32768 x 32767"},
               {0x0005FFFF, 0xFFFD0001, 0xFFFFFFF1, "5 x -3"}});
  Check(mpyhl, {{0x00030000, 0x00000004, 12, "hi(a) x lo(b)"},
                {0xFFFF0000, 0x00000002, 0xFFFFFFFE, "-1 x 2"},
                {0x80000000, 0x00008000, 0x40000000, "-32768^2"},
                {0x7FFF0005, 0x00008000, 0xC0008000, "32767 x -32768"},
                {0x0005FFFF, 0xFFFFFFFD, 0xFFFFFFF1, "5 x -3"}});
  Check(mpylh, {{0x00000003, 0x00040000, 12, "lo(a) x hi(b)"},
                {0x0000FFFF, 0x00020000, 0xFFFFFFFE, "-1 x 2"},
                {0x00008000, 0x80000000, 0x40000000, "-32768^2"},
                {0x00007FFF, 0x80000005, 0xC0008000, "32767 x -32768"},
                {0xFFFF0005, 0xFFFD1234, 0xFFFFFFF1, "5 x -3"}});
}

TEST(C64xMultiply, SmpyDoublesAndSaturatesMinusOneSquared) {
  const auto smpy = [](uint32_t a, uint32_t b) { return static_cast<uint32_t>(_smpy(a, b)); };
  Check(smpy, {{0x00000003, 0x00000004, 24, "(3 x 4) << 1"},
               {0x00008000, 0x00008000, 0x7FFFFFFF, "Q15 -1 x -1 = +1 saturates"},
               {0x00008000, 0x00007FFF, 0x80010000, "-32768 x 32767 x 2 = -2147418112"},
               {0x00007FFF, 0x00007FFF, 0x7FFE0002, "32767^2 x 2 = 2147352578"},
               {0x0000FFFF, 0x00008000, 0x00010000, "-1 x -32768 x 2 = 65536"},
               {0x00004000, 0x00004000, 0x20000000, "Q15 0.5 x 0.5 = Q31 0.25"}});
}

TEST(C64xMultiply, Mpyu4GivesFourUnsignedProductsInAPair) {
  struct PairCase {
    uint32_t a, b, lo, hi;
    const char* why;
  };
  const std::vector<PairCase> cases = {
      {0x04030201, 0x01010101, 0x00020001, 0x00040003, "lo = b1:b0, hi = b3:b2"},
      {0xFFFFFFFF, 0xFFFFFFFF, 0xFE01FE01, 0xFE01FE01, "255^2 = 0xFE01, unsigned"},
      {0x80808080, 0x02020202, 0x01000100, 0x01000100, "128 x 2 = 0x100"},
      {0x000000FF, 0xFFFFFF00, 0x00000000, 0x00000000, "no cross-byte products"},
      {0x10FF0002, 0x10020080, 0x00000100, 0x010001FE, "2 x 0x80; 0xFF x 2; 0x10 x 0x10"}};
  for (const PairCase& c : cases) {
    const dm642_pair p = _mpyu4(c.a, c.b);
    EXPECT_EQ(_lo(p), c.lo) << c.why;
    EXPECT_EQ(_hi(p), c.hi) << c.why;
  }
}

TEST(C64xMultiply, Mpy2GivesTwoSignedProductsInAPair) {
  struct PairCase {
    uint32_t a, b, lo, hi;
    const char* why;
  };
  const std::vector<PairCase> cases = {
      {0x00030002, 0x00050004, 8, 15, "lo x lo, hi x hi"},
      {0x80008000, 0x80008000, 0x40000000, 0x40000000, "-32768^2 = 2^30, no overflow"},
      {0xFFFF0001, 0x0002FFFF, 0xFFFFFFFF, 0xFFFFFFFE, "1 x -1; -1 x 2"},
      {0x7FFF8000, 0x7FFF7FFF, 0xC0008000, 0x3FFF0001, "-32768 x 32767; 32767^2"},
      {0x00000000, 0x12345678, 0, 0, "zero"}};
  for (const PairCase& c : cases) {
    const dm642_pair p = _mpy2(c.a, c.b);
    EXPECT_EQ(_lo(p), c.lo) << c.why;
    EXPECT_EQ(_hi(p), c.hi) << c.why;
  }
}

TEST(C64xMultiply, DotProducts) {
  const auto dotp2 = [](uint32_t a, uint32_t b) { return static_cast<uint32_t>(_dotp2(a, b)); };
  Check(dotp2, {{0x00030002, 0x00050004, 23, "2 x 4 + 3 x 5"},
                {0x80008000, 0x80008000, 0x80000000, "2^30 + 2^30 = 2^31 wraps to INT_MIN"},
                {0x80007FFF, 0x80007FFF, 0x7FFF0001, "2^30 + 32767^2 = 2147418113 fits"},
                {0xFFFF0001, 0x00010001, 0, "-1 + 1"},
                {0x80000001, 0x7FFFFFFF, 0xC0007FFF, "-32768 x 32767 + 1 x -1 = -1073709057"}});
  Check(_dotpu4, {{0x01020304, 0x01010101, 10, "byte sum"},
                  {0xFFFFFFFF, 0xFFFFFFFF, 260100, "4 x 255^2, the largest"},
                  {0x01020304, 0x04030201, 20, "4 + 6 + 6 + 4"},
                  {0x000000FF, 0x000000FF, 65025, "one lane"},
                  {0x80808080, 0x01000100, 256, "0x80 is 128, unsigned"}});
  const auto dotpsu4 = [](uint32_t a, uint32_t b) { return static_cast<uint32_t>(_dotpsu4(a, b)); };
  Check(dotpsu4, {{0x01020304, 0x01010101, 10, "positive bytes"},
                  {0xFFFFFFFF, 0x01010101, static_cast<uint32_t>(-4), "a's bytes are -1"},
                  {0x80808080, 0xFFFFFFFF, static_cast<uint32_t>(-130560), "4 x -128 x 255"},
                  {0x7F7F7F7F, 0xFFFFFFFF, 129540, "4 x 127 x 255"},
                  {0x80FF017F, 0x02030405, 380, "-256 - 3 + 4 + 635"}});
  const auto dotprsu2 = [](uint32_t a, uint32_t b) {
    return static_cast<uint32_t>(_dotprsu2(a, b));
  };
  Check(dotprsu2,
        {{0x00010001, 0x80008000, 1, "(32768 + 32768 + 2^15) >> 16 = 1"},
         {0x00000001, 0x00008000, 1, "32768 + 2^15 = 2^16: half rounds up"},
         {0x00000001, 0x00007FFF, 0, "32767 + 2^15 = 65535: below half"},
         {0x7FFF7FFF, 0xFFFFFFFF, 65533, "2 x 32767 x 65535 needs 33 bits; + 2^15 >> 16"},
         {0x80008000, 0xFFFFFFFF, static_cast<uint32_t>(-65535),
          "-4294901760 + 2^15 >> 16 = floor(-65534.5)"},
         {0x0000FFFF, 0x00008000, 0, "-32768 + 2^15 = 0: -0.5 -> 0"},
         {0x0000FFFF, 0x00008001, static_cast<uint32_t>(-1), "-32769 + 2^15 = -1 -> -1"}});
}

TEST(C64xLong40, LsaddSaturatesAtBit39) {
  struct L {
    int32_t a;
    int64_t b, want;
    const char* why;
  };
  const std::vector<L> cases = {
      {1, 2, 3, "in range"},
      {1, kL40Max, kL40Max, "2^39 - 1 + 1 saturates"},
      {-1, kL40Min, kL40Min, "-2^39 - 1 saturates"},
      {INT32_MAX, 0x7F00000000, 0x7F7FFFFFFF, "beyond 32 bits, within 40"},
      {-5, 0, -5, "a is sign-extended"},
      {INT32_MIN, -0x7F80000000, kL40Min, "-2^31 - 0x7F80000000 = -2^39 exactly"}};
  for (const L& c : cases) EXPECT_EQ(_lsadd(c.a, c.b), c.want) << c.why;
}

TEST(C64xLong40, LabsLnormSat) {
  struct L {
    int64_t a, want;
    const char* why;
  };
  const std::vector<L> labs = {{5, 5, "positive"},
                               {-5, 5, "negative"},
                               {0, 0, "zero"},
                               {kL40Min, kL40Max, "|-2^39| saturates"},
                               {kL40Max, kL40Max, "largest"},
                               {-0x100000000, 0x100000000, "beyond 32 bits"}};
  for (const L& c : labs) EXPECT_EQ(_labs(c.a), c.want) << c.why;
  const std::vector<L> lnorm = {{0, 39, "_lnorm(0) = 39"},
                                {-1, 39, "_lnorm(-1) = 39"},
                                {1, 38, "1 << 38"},
                                {kL40Max, 0, "normalised"},
                                {kL40Min, 0, "normalised"},
                                {0x80000000, 7, "2^31 << 7 = 2^38"},
                                {-0x80000000LL, 8, "-2^31 << 8 = -2^39"},
                                {0x7FFFFFFF, 8, "bit 30 is the top: 38 - 30"}};
  for (const L& c : lnorm) EXPECT_EQ(static_cast<int64_t>(_lnorm(c.a)), c.want) << c.why;
  const std::vector<L> sat = {{5, 5, "in range"},
                              {0x80000000, INT32_MAX, "2^31 clamps"},
                              {-0x80000001LL, INT32_MIN, "-2^31 - 1 clamps"},
                              {kL40Max, INT32_MAX, "40-bit max"},
                              {kL40Min, INT32_MIN, "40-bit min"},
                              {-0x80000000LL, INT32_MIN, "-2^31 exact"},
                              {0x7FFFFFFF, INT32_MAX, "2^31 - 1 exact"}};
  for (const L& c : sat) EXPECT_EQ(_sat(c.a), c.want) << c.why;
}

TEST(C64xLong40, LongArithmeticWrapsAtBit39) {
  EXPECT_EQ(dm642_l40_wrap(0x8000000000), kL40Min) << "2^39 wraps to -2^39";
  EXPECT_EQ(dm642_l40_wrap(0x10000000005), 5) << "2^40 + 5 = 5 modulo 2^40";
  EXPECT_EQ(dm642_l40_wrap(-0x8000000001), kL40Max) << "-2^39 - 1 wraps to 2^39 - 1";
  EXPECT_EQ(dm642_l40_add(kL40Max, 1), kL40Min) << "long add wraps";
  EXPECT_EQ(dm642_l40_add(kL40Min, -1), kL40Max) << "long subtract wraps";
  EXPECT_EQ(dm642_l40_mul(0x4000000000, 2), kL40Min) << "2^38 x 2 wraps";
  EXPECT_EQ(dm642_l40_mul(3, -2), -6) << "signs";
}

TEST(C64xMemory, Ld4St4AreLittleEndianAndUnaligned) {
  const uint8_t bytes[6] = {0x00, 0x01, 0x02, 0x03, 0x04, 0x05};
  EXPECT_EQ(dm642_ld4(bytes), 0x03020100u) << "b0 = p[0]";
  EXPECT_EQ(dm642_ld4(bytes + 1), 0x04030201u) << "unaligned";
  uint8_t out[5] = {0xAA, 0, 0, 0, 0};
  dm642_st4(out + 1, 0x0D0C0B0Au);
  EXPECT_EQ(out[0], 0xAA);
  EXPECT_EQ(out[1], 0x0A);
  EXPECT_EQ(out[4], 0x0D);
}

}  // namespace
