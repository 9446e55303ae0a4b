#pragma once
inline constexpr double SurfaceGravity = 9.81;
