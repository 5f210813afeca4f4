// Prints every internal function of POV-Ray 3.7 at two chosen points, one line each,
// "number value". make_internal_values.sh runs it through POV-Ray; the unit test
// (functions_test.cpp) runs it through povtrace and compares.
#version 3.7;
#macro Show(N, V) #debug concat(str(N, 0, 0), " ", str(V, 0, 12), "\n") #end
#declare F0 = function { internal(0) }
Show(0, F0(0.3, 0.45, -0.2, 0.6, 0.9, 1.2, 1.5, 1.8))
Show(0, F0(-0.7, 0.25, 0.55, 0.6, 0.9, 1.2, 1.5, 1.8))
#declare F1 = function { internal(1) }
Show(1, F1(0.3, 0.45, -0.2, 0.6, 0.9, 1.2, 1.5, 1.8))
Show(1, F1(-0.7, 0.25, 0.55, 0.6, 0.9, 1.2, 1.5, 1.8))
#declare F2 = function { internal(2) }
Show(2, F2(0.3, 0.45, -0.2, 0.6, 0.9, 1.2, 1.5, 1.8))
Show(2, F2(-0.7, 0.25, 0.55, 0.6, 0.9, 1.2, 1.5, 1.8))
#declare F3 = function { internal(3) }
Show(3, F3(0.3, 0.45, -0.2, 0.6, 0.9, 1.2, 1.5, 1.8))
Show(3, F3(-0.7, 0.25, 0.55, 0.6, 0.9, 1.2, 1.5, 1.8))
#declare F4 = function { internal(4) }
Show(4, F4(0.3, 0.45, -0.2, 0.6, 0.9))
Show(4, F4(-0.7, 0.25, 0.55, 0.6, 0.9))
#declare F5 = function { internal(5) }
Show(5, F5(0.3, 0.45, -0.2, 0.6, 0.9))
Show(5, F5(-0.7, 0.25, 0.55, 0.6, 0.9))
#declare F6 = function { internal(6) }
Show(6, F6(0.3, 0.45, -0.2, 0.6, 0.9, 1.2, 1.5, 1.8))
Show(6, F6(-0.7, 0.25, 0.55, 0.6, 0.9, 1.2, 1.5, 1.8))
#declare F7 = function { internal(7) }
Show(7, F7(0.3, 0.45, -0.2, 0.6, 0.9, 1.2, 1.5))
Show(7, F7(-0.7, 0.25, 0.55, 0.6, 0.9, 1.2, 1.5))
#declare F8 = function { internal(8) }
Show(8, F8(0.3, 0.45, -0.2, 0.6, 0.9))
Show(8, F8(-0.7, 0.25, 0.55, 0.6, 0.9))
#declare F9 = function { internal(9) }
Show(9, F9(0.3, 0.45, -0.2, 0.6))
Show(9, F9(-0.7, 0.25, 0.55, 0.6))
#declare F10 = function { internal(10) }
Show(10, F10(0.3, 0.45, -0.2, 0.6, 0.9, 1.2, 1.5))
Show(10, F10(-0.7, 0.25, 0.55, 0.6, 0.9, 1.2, 1.5))
#declare F11 = function { internal(11) }
Show(11, F11(0.3, 0.45, -0.2, 0.6))
Show(11, F11(-0.7, 0.25, 0.55, 0.6))
#declare F12 = function { internal(12) }
Show(12, F12(0.3, 0.45, -0.2, 0.6))
Show(12, F12(-0.7, 0.25, 0.55, 0.6))
#declare F13 = function { internal(13) }
Show(13, F13(0.3, 0.45, -0.2, 0.6))
Show(13, F13(-0.7, 0.25, 0.55, 0.6))
#declare F14 = function { internal(14) }
Show(14, F14(0.3, 0.45, -0.2, 0.6))
Show(14, F14(-0.7, 0.25, 0.55, 0.6))
#declare F15 = function { internal(15) }
Show(15, F15(0.3, 0.45, -0.2, 0.6, 0.9, 1.2, 1.5, 1.8, 2.1))
Show(15, F15(-0.7, 0.25, 0.55, 0.6, 0.9, 1.2, 1.5, 1.8, 2.1))
#declare F16 = function { internal(16) }
Show(16, F16(0.3, 0.45, -0.2, 0.6, 0.9, 1.2, 1.5, 1.8, 2.1))
Show(16, F16(-0.7, 0.25, 0.55, 0.6, 0.9, 1.2, 1.5, 1.8, 2.1))
#declare F17 = function { internal(17) }
Show(17, F17(0.3, 0.45, -0.2, 0.6, 0.9, 1.2))
Show(17, F17(-0.7, 0.25, 0.55, 0.6, 0.9, 1.2))
#declare F18 = function { internal(18) }
Show(18, F18(0.3, 0.45, -0.2, 0.6))
Show(18, F18(-0.7, 0.25, 0.55, 0.6))
#declare F19 = function { internal(19) }
Show(19, F19(0.3, 0.45, -0.2, 0.6, 0.9, 1.2, 1.5))
Show(19, F19(-0.7, 0.25, 0.55, 0.6, 0.9, 1.2, 1.5))
#declare F20 = function { internal(20) }
Show(20, F20(0.3, 0.45, -0.2, 0.6, 0.9, 1.2))
Show(20, F20(-0.7, 0.25, 0.55, 0.6, 0.9, 1.2))
#declare F21 = function { internal(21) }
Show(21, F21(0.3, 0.45, -0.2, 0.6, 0.9, 1.2, 1.5, 1.8, 2.1))
Show(21, F21(-0.7, 0.25, 0.55, 0.6, 0.9, 1.2, 1.5, 1.8, 2.1))
#declare F22 = function { internal(22) }
Show(22, F22(0.3, 0.45, -0.2, 0.6))
Show(22, F22(-0.7, 0.25, 0.55, 0.6))
#declare F23 = function { internal(23) }
Show(23, F23(0.3, 0.45, -0.2, 0.6))
Show(23, F23(-0.7, 0.25, 0.55, 0.6))
#declare F24 = function { internal(24) }
Show(24, F24(0.3, 0.45, -0.2, 0.6, 0.9, 1.2, 1.5, 1.8, 2.1, 2.4, 2.7, 3, 3.3))
Show(24, F24(-0.7, 0.25, 0.55, 0.6, 0.9, 1.2, 1.5, 1.8, 2.1, 2.4, 2.7, 3, 3.3))
#declare F25 = function { internal(25) }
Show(25, F25(0.3, 0.45, -0.2, 2, 1, 0.3, 1, 1, 0.8, 20))
Show(25, F25(-0.7, 0.25, 0.55, 2, 1, 0.3, 1, 1, 0.8, 20))
#declare F26 = function { internal(26) }
Show(26, F26(0.3, 0.45, -0.2, 0, 1, 0.3, 1, 0, 0.5, 0))
Show(26, F26(-0.7, 0.25, 0.55, 0, 1, 0.3, 1, 0, 0.5, 0))
#declare F27 = function { internal(27) }
Show(27, F27(0.3, 0.45, -0.2, 0.6))
Show(27, F27(-0.7, 0.25, 0.55, 0.6))
#declare F28 = function { internal(28) }
Show(28, F28(0.3, 0.45, -0.2, 0.6))
Show(28, F28(-0.7, 0.25, 0.55, 0.6))
#declare F29 = function { internal(29) }
Show(29, F29(0.3, 0.45, -0.2, 0.5, 2, 3.5, 0.3, 1, 2))
Show(29, F29(-0.7, 0.25, 0.55, 0.5, 2, 3.5, 0.3, 1, 2))
#declare F30 = function { internal(30) }
Show(30, F30(0.3, 0.45, -0.2, 0.6))
Show(30, F30(-0.7, 0.25, 0.55, 0.6))
#declare F31 = function { internal(31) }
Show(31, F31(0.3, 0.45, -0.2, 0.6, 0.9, 1.2))
Show(31, F31(-0.7, 0.25, 0.55, 0.6, 0.9, 1.2))
#declare F32 = function { internal(32) }
Show(32, F32(0.3, 0.45, -0.2, 0.6, 0.9, 1.2, 1.5))
Show(32, F32(-0.7, 0.25, 0.55, 0.6, 0.9, 1.2, 1.5))
#declare F33 = function { internal(33) }
Show(33, F33(0.3, 0.45, -0.2, 0.6, 0.9, 1.2))
Show(33, F33(-0.7, 0.25, 0.55, 0.6, 0.9, 1.2))
#declare F34 = function { internal(34) }
Show(34, F34(0.3, 0.45, -0.2, 0.6, 0.9, 1.2, 1.5, 1.8, 2.1))
Show(34, F34(-0.7, 0.25, 0.55, 0.6, 0.9, 1.2, 1.5, 1.8, 2.1))
#declare F35 = function { internal(35) }
Show(35, F35(0.3, 0.45, -0.2, 0.6))
Show(35, F35(-0.7, 0.25, 0.55, 0.6))
#declare F36 = function { internal(36) }
Show(36, F36(0.3, 0.45, -0.2, 0.6))
Show(36, F36(-0.7, 0.25, 0.55, 0.6))
#declare F37 = function { internal(37) }
Show(37, F37(0.3, 0.45, -0.2, 0.6, 0.9, 1.2, 1.5))
Show(37, F37(-0.7, 0.25, 0.55, 0.6, 0.9, 1.2, 1.5))
#declare F38 = function { internal(38) }
Show(38, F38(0.3, 0.45, -0.2, 0.6))
Show(38, F38(-0.7, 0.25, 0.55, 0.6))
#declare F39 = function { internal(39) }
Show(39, F39(0.3, 0.45, -0.2, 0.6, 0.9, 1.2, 1.5, 1.8, 2.1))
Show(39, F39(-0.7, 0.25, 0.55, 0.6, 0.9, 1.2, 1.5, 1.8, 2.1))
#declare F40 = function { internal(40) }
Show(40, F40(0.3, 0.45, -0.2, 0.5, 0.5, 1, 0.2, 1))
Show(40, F40(-0.7, 0.25, 0.55, 0.5, 0.5, 1, 0.2, 1))
#declare F41 = function { internal(41) }
Show(41, F41(0.3, 0.45, -0.2, 0.6))
Show(41, F41(-0.7, 0.25, 0.55, 0.6))
#declare F42 = function { internal(42) }
Show(42, F42(0.3, 0.45, -0.2, 0.6))
Show(42, F42(-0.7, 0.25, 0.55, 0.6))
#declare F43 = function { internal(43) }
Show(43, F43(0.3, 0.45, -0.2, 0.6))
Show(43, F43(-0.7, 0.25, 0.55, 0.6))
#declare F44 = function { internal(44) }
Show(44, F44(0.3, 0.45, -0.2, 0.6, 0.9, 1.2, 1.5))
Show(44, F44(-0.7, 0.25, 0.55, 0.6, 0.9, 1.2, 1.5))
#declare F45 = function { internal(45) }
Show(45, F45(0.3, 0.45, -0.2, 0.6))
Show(45, F45(-0.7, 0.25, 0.55, 0.6))
#declare F46 = function { internal(46) }
Show(46, F46(0.3, 0.45, -0.2, 0.6, 0.9, 1.2))
Show(46, F46(-0.7, 0.25, 0.55, 0.6, 0.9, 1.2))
#declare F47 = function { internal(47) }
Show(47, F47(0.3, 0.45, -0.2))
Show(47, F47(-0.7, 0.25, 0.55))
#declare F48 = function { internal(48) }
Show(48, F48(0.3, 0.45, -0.2, 0.6))
Show(48, F48(-0.7, 0.25, 0.55, 0.6))
#declare F49 = function { internal(49) }
Show(49, F49(0.3, 0.45, -0.2, 0.6))
Show(49, F49(-0.7, 0.25, 0.55, 0.6))
#declare F50 = function { internal(50) }
Show(50, F50(0.3, 0.45, -0.2, 0.6, 0.9, 1.2, 1.5, 1.8, 2.1, 2.4))
Show(50, F50(-0.7, 0.25, 0.55, 0.6, 0.9, 1.2, 1.5, 1.8, 2.1, 2.4))
#declare F51 = function { internal(51) }
Show(51, F51(0.3, 0.45, -0.2, 0.6, 0.9, 1.2, 1.5, 1.8))
Show(51, F51(-0.7, 0.25, 0.55, 0.6, 0.9, 1.2, 1.5, 1.8))
#declare F52 = function { internal(52) }
Show(52, F52(0.3, 0.45, -0.2, 3, 0.5, 0.1, 0.05, 0, 0))
Show(52, F52(-0.7, 0.25, 0.55, 3, 0.5, 0.1, 0.05, 0, 0))
#declare F53 = function { internal(53) }
Show(53, F53(0.3, 0.45, -0.2, 0.6))
Show(53, F53(-0.7, 0.25, 0.55, 0.6))
#declare F54 = function { internal(54) }
Show(54, F54(0.3, 0.45, -0.2, 0.6))
Show(54, F54(-0.7, 0.25, 0.55, 0.6))
#declare F55 = function { internal(55) }
Show(55, F55(0.3, 0.45, -0.2, 0.6))
Show(55, F55(-0.7, 0.25, 0.55, 0.6))
#declare F56 = function { internal(56) }
Show(56, F56(0.3, 0.45, -0.2, 0.6, 0.9, 1.2))
Show(56, F56(-0.7, 0.25, 0.55, 0.6, 0.9, 1.2))
#declare F57 = function { internal(57) }
Show(57, F57(0.3, 0.45, -0.2))
Show(57, F57(-0.7, 0.25, 0.55))
#declare F58 = function { internal(58) }
Show(58, F58(0.3, 0.45, -0.2, 2, 3.5, 0.5, 0.2, 0.4, 2))
Show(58, F58(-0.7, 0.25, 0.55, 2, 3.5, 0.5, 0.2, 0.4, 2))
#declare F59 = function { internal(59) }
Show(59, F59(0.3, 0.45, -0.2, 0.5, 2, 3, 1, 2, 2))
Show(59, F59(-0.7, 0.25, 0.55, 0.5, 2, 3, 1, 2, 2))
#declare F60 = function { internal(60) }
Show(60, F60(0.3, 0.45, -0.2, 0.2, 0.8, 0.6, 0.7))
Show(60, F60(-0.7, 0.25, 0.55, 0.2, 0.8, 0.6, 0.7))
#declare F61 = function { internal(61) }
Show(61, F61(0.3, 0.45, -0.2, 0.6))
Show(61, F61(-0.7, 0.25, 0.55, 0.6))
#declare F62 = function { internal(62) }
Show(62, F62(0.3, 0.45, -0.2, 0.6, 0.9, 1.2, 1.5, 1.8))
Show(62, F62(-0.7, 0.25, 0.55, 0.6, 0.9, 1.2, 1.5, 1.8))
#declare F63 = function { internal(63) }
Show(63, F63(0.3, 0.45, -0.2, 0.6, 0.9, 1.2, 1.5))
Show(63, F63(-0.7, 0.25, 0.55, 0.6, 0.9, 1.2, 1.5))
#declare F64 = function { internal(64) }
Show(64, F64(0.3, 0.45, -0.2, 0.5, 0.1, 1.5, 0, 0, 0.7))
Show(64, F64(-0.7, 0.25, 0.55, 0.5, 0.1, 1.5, 0, 0, 0.7))
#declare F65 = function { internal(65) }
Show(65, F65(0.3, 0.45, -0.2, 0.6))
Show(65, F65(-0.7, 0.25, 0.55, 0.6))
#declare F66 = function { internal(66) }
Show(66, F66(0.3, 0.45, -0.2, 0.6, 0.9, 1.2, 1.5))
Show(66, F66(-0.7, 0.25, 0.55, 0.6, 0.9, 1.2, 1.5))
#declare F67 = function { internal(67) }
Show(67, F67(0.3, 0.45, -0.2, 0.6, 0.9, 1.2, 1.5, 1.8, 2.1, 2.4))
Show(67, F67(-0.7, 0.25, 0.55, 0.6, 0.9, 1.2, 1.5, 1.8, 2.1, 2.4))
#declare F68 = function { internal(68) }
Show(68, F68(0.3, 0.45, -0.2, 0.6, 0.9))
Show(68, F68(-0.7, 0.25, 0.55, 0.6, 0.9))
#declare F69 = function { internal(69) }
Show(69, F69(0.3, 0.45, -0.2))
Show(69, F69(-0.7, 0.25, 0.55))
#declare F70 = function { internal(70) }
Show(70, F70(0.3, 0.45, -0.2, 0.6, 0.9))
Show(70, F70(-0.7, 0.25, 0.55, 0.6, 0.9))
#declare F71 = function { internal(71) }
Show(71, F71(0.3, 0.45, -0.2, 0.6, 0.9, 1.2))
Show(71, F71(-0.7, 0.25, 0.55, 0.6, 0.9, 1.2))
#declare F72 = function { internal(72) }
Show(72, F72(0.3, 0.45, -0.2, 0.6))
Show(72, F72(-0.7, 0.25, 0.55, 0.6))
#declare F73 = function { internal(73) }
Show(73, F73(0.3, 0.45, -0.2, 0.6))
Show(73, F73(-0.7, 0.25, 0.55, 0.6))
#declare F74 = function { internal(74) }
Show(74, F74(0.3, 0.45, -0.2, 0.6, 0.9))
Show(74, F74(-0.7, 0.25, 0.55, 0.6, 0.9))
#declare F75 = function { internal(75) }
Show(75, F75(0.3, 0.45, -0.2, 0.6, 0.9, 1.2, 1.5, 1.8, 2.1))
Show(75, F75(-0.7, 0.25, 0.55, 0.6, 0.9, 1.2, 1.5, 1.8, 2.1))
#declare F76 = function { internal(76) }
Show(76, F76(0.3, 0.45, -0.2))
Show(76, F76(-0.7, 0.25, 0.55))
#declare F78 = function { internal(78) }
Show(78, F78(0.3, 0.45, -0.2, 3))
Show(78, F78(-0.7, 0.25, 0.55, 3))
