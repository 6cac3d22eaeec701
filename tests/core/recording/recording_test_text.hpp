#pragma once
// Small recordings as text, shared by the recording reader and writer tests.

#include <string>

namespace insoled::core::test {

inline const std::string header_row_with_state =
    "t_s,l_toe,l_met1,l_met5,l_mid,l_heel,r_toe,r_met1,r_met5,r_mid,r_heel,state\n";
inline const std::string header_row_without_state =
    "t_s,l_toe,l_met1,l_met5,l_mid,l_heel,r_toe,r_met1,r_met5,r_mid,r_heel\n";

// The example of PROTOCOL.md section 5.
inline const std::string protocol_example =
    "# insole-recording: 1\n"
    "# subject: S07\n"
    "# group: patient\n"
    "# height_m: 1.67\n"
    "# fs_hz: 100\n" +
    header_row_with_state +
    "0.00,6.12,9.80,4.33,3.10,22.40,5.95,10.20,4.01,2.88,21.70,0\n"
    "0.01,6.10,9.84,4.30,3.12,22.37,5.99,10.18,4.05,2.90,21.74,0\n";

}  // namespace insoled::core::test
