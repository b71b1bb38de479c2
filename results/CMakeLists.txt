# Metrics, outage tables, SQLite store and report: code arrives with the end-to-end issue.
sumonav_module(results DEPS sumonav::core)
