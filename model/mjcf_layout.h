// Where the MJCF stores each plant parameter. assets/ankle.xml follows this layout,
// the actuator callbacks read it, and read_plant_parameters() maps it onto
// PlantParameters. Every actuator is of MuJoCo's user dynamics, gain and bias types
// and carries its kind in actuator_user[0].
#pragma once

namespace has::mjcf {

// actuator_user[0]
inline constexpr double kKindValve = 1.0;  // a pneumatic muscle with its valve (eqs. 1, 2)
inline constexpr double kKindMotor = 2.0;  // the DC motor (eqs. 4, 5)

// Valve actuators. The transmission is the ankle joint with gear = +r (muscle 1) or
// -r (muscle 2): the actuator force is the string force F_k and gear * F_k its torque
// (eq. 3), and the actuator length gear * theta is the string's pull-out length.
inline constexpr int kDynLp = 0, kDynRp = 1;
inline constexpr int kGainAlpha = 0, kGainBeta = 1, kGainKeps = 2, kGainL0 = 3;
inline constexpr int kGainSlackLaw = 4;    // 0 = hard flag, 1 = smooth (logistic)
inline constexpr int kGainSlackWidth = 5;  // logistic width, same units as L0 eps
inline constexpr int kBiasGamma = 0;

// Motor actuator (gear 1). Its torque limit tau_m_max is the MJCF forcerange, active
// when forcelimited="true".
inline constexpr int kDynLm = 0, kDynRm = 1, kDynVc = 2;
inline constexpr int kGainKi = 0;

}  // namespace has::mjcf
