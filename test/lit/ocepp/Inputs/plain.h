// Input of command-line.test.
constexpr int plain_value = 7;
