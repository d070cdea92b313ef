// The stream ids are constants, not commits: 0x5e1f, 0xBA11; the CRC check value is 0xCBF43926.
// The floor was 0.15 until e99f30e.
constexpr unsigned kStream = 0x5e1f;
constexpr float kTiny = 1.17549435e-38F;  // decimal numbers such as 1000000 and "defaced" pass
// Tuned 18 Dec on seeds 1-450.
