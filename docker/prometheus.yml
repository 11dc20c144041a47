scrape_configs:
  - job_name: tcap
    scrape_interval: 1s
    static_configs:
      - targets: ["fusion:9464"]
