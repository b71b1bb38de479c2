# The results layer: summary.json, outages.csv, results.sqlite, tracks.geojson and the
# self-contained report.html of a run (docs/results.md).
find_package(SQLite3 REQUIRED)

sumonav_module(results
  SOURCES
    src/outage_statistics.cpp src/monte_carlo_statistics.cpp src/run_summary.cpp src/tracks_geojson.cpp
    src/results_store.cpp src/results_store_db.cpp src/results_store_work.cpp src/results_store_merge.cpp
    src/html_text.cpp src/svg_plot.cpp src/svg_map.cpp src/svg_charts.cpp src/svg_distribution_charts.cpp
    src/svg_sky.cpp src/sky_track_key.cpp
    src/report_tables.cpp src/report_html.cpp src/canyon_report.cpp src/canyon_over_day_figure.cpp src/canyon_files.cpp
    src/regression.cpp src/nav_csv.cpp src/run_folder_files.cpp src/gnss_availability_summary.cpp src/report_gnss_availability.cpp
    src/ablation_statistics.cpp src/ablation_report.cpp
  DEPS sumonav::core nlohmann_json::nlohmann_json
  PRIVATE_DEPS SQLite::SQLite3)
