# The sensors: IMU and odometer error models, GNSS synthesis (broadcast ephemerides, the sky,
# the receiver, fixes, RINEX and NMEA output), outage schedules and zones, the canyon survey.
sumonav_module(sensors
  SOURCES src/kepler_ephemeris.cpp src/glonass_ephemeris.cpp src/rinex_nav.cpp src/atmosphere.cpp src/gnss_pvt.cpp
    src/gnss_config.cpp src/tracking_noise.cpp src/satellite_sky.cpp src/outage_schedule.cpp
    src/canyon_visibility.cpp src/gnss_fix.cpp src/gnss_receiver.cpp src/gnss_signals.cpp src/sensor_csv.cpp src/sensor_log_reader.cpp
    src/obs_from_nav.cpp src/rinex_obs_reader.cpp
    src/gps_calendar.cpp src/nominal_constellation.cpp src/yuma_almanac.cpp src/rinex_obs_writer.cpp
    src/nominal_orbit.cpp src/nominal_gnss_constellations.cpp src/nominal_glonass_constellation.cpp
    src/rinex_nav_writer.cpp src/nmea_writer.cpp src/nmea_reader.cpp src/log_columns.cpp src/imu_frame.cpp
    src/log_warnings.cpp src/log_time_checks.cpp
    src/canyon_survey.cpp src/canyon_road_survey.cpp src/canyon_over_day.cpp src/gnss_availability.cpp
    src/config_field.cpp src/imu_config.cpp src/bias_instability.cpp src/imu_model.cpp
    src/odometer_config.cpp src/odometer_model.cpp src/error_sources.cpp src/allan_deviation.cpp src/ziggurat_normal.cpp
  DEPS sumonav::core sumonav::maps)
