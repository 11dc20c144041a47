# The Prometheus image's scrape config (podman-compose 1.0.3 ignores the compose file's
# `configs:`, which says the same): fusion's metrics with the rig's token as the basic-auth
# password, mounted as the compose secret metrics_token.
scrape_configs:
  - job_name: tcap
    scrape_interval: 1s
    basic_auth:
      username: tcap
      password_file: /run/secrets/metrics_token
    static_configs:
      - targets: ["fusion:9464"]
