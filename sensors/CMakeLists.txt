# IMU, odometer and GNSS synthesis: code arrives with the sensor issue.
sumonav_module(sensors DEPS sumonav::core sumonav::maps)
