// Deployment files come from the cluster config: the checked-in ones must be current, and
// what is rendered must describe the rig (a service or Deployment per node).
#include "orchestration/cluster/cluster_render.h"

#include <gtest/gtest.h>

#include "tests/orchestration/process/process_test_util.h"
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <fstream>
#include <sstream>

namespace tcap {
namespace {

const std::string kRoot = TCAP_SOURCE_DIR;

using testing_process::Slurp;

TEST(ClusterRender, CheckedInComposeAndKubernetesFilesAreCurrent) {
  const ClusterConfig c = LoadClusterConfig(kRoot + "/orchestration/configs/synthetic-8.yaml");
  EXPECT_EQ(Slurp(kRoot + "/docker/compose.synthetic-8.yaml"), RenderCompose(c))
      << "docker/compose.synthetic-8.yaml is stale: run build/bin/tcap cluster --config "
         "orchestration/configs/synthetic-8.yaml render --compose > docker/compose.synthetic-8.yaml";
  EXPECT_EQ(Slurp(kRoot + "/docker/kubernetes.synthetic-8.yaml"), RenderKubernetes(c))
      << "docker/kubernetes.synthetic-8.yaml is stale: render it again with --kubernetes";
}

TEST(ClusterRender, ComposeHasFusionEveryEdgeAndPrometheusTalkingUnicast) {
  const ClusterConfig c = LoadClusterConfig(kRoot + "/orchestration/configs/synthetic-8.yaml");
  const YAML::Node compose = YAML::Load(RenderCompose(c));
  const YAML::Node services = compose["services"];
  ASSERT_TRUE(services["fusion"]);
  ASSERT_TRUE(services["prometheus"]);
  for (int i = 0; i < 8; ++i) {
    const YAML::Node edge = services["edge-" + std::to_string(i)];
    ASSERT_TRUE(edge) << i;
    EXPECT_EQ(edge["image"].as<std::string>(), "tcap-edge:latest");
    // A synthetic rig runs the image's simulation node.
    EXPECT_EQ(edge["entrypoint"].as<std::vector<std::string>>(), std::vector<std::string>{"/opt/tcap/bin/tcap-edge-sim"});
    std::vector<std::string> args = edge["command"].as<std::vector<std::string>>();
    const auto peers = std::find(args.begin(), args.end(), "--peers");
    ASSERT_NE(peers, args.end());
    EXPECT_NE((peers + 1)->find("fusion,edge-0"), std::string::npos);  // every service is a peer
    EXPECT_NE(std::find(args.begin(), args.end(), "lan-unicast"), args.end());
  }
}

TEST(ClusterRender, KubernetesPinsEachNodeToItsHost) {
  const ClusterConfig c = LoadClusterConfig(kRoot + "/orchestration/configs/synthetic-8.yaml");
  const std::vector<YAML::Node> docs = YAML::LoadAll(RenderKubernetes(c));
  ASSERT_EQ(docs.size(), 10u);  // fusion, 8 edges, the metrics Service
  int on_b = 0;
  for (const YAML::Node& d : docs) {
    if (d["kind"].as<std::string>() != "Deployment") continue;
    const std::string host = d["spec"]["template"]["spec"]["nodeSelector"]["kubernetes.io/hostname"].as<std::string>();
    on_b += host == "capture-b";
    EXPECT_TRUE(d["spec"]["template"]["spec"]["hostNetwork"].as<bool>());
  }
  EXPECT_EQ(on_b, 4);
}


TEST(ClusterRender, PartsAndFitAreInTheContainerCommands) {
  const ClusterConfig c = LoadClusterConfig(kRoot + "/orchestration/configs/synthetic-total-6.yaml");
  auto has = [](const std::vector<std::string>& args, const std::string& flag, const std::string& value) {
    const auto it = std::find(args.begin(), args.end(), flag);
    return it != args.end() && (value.empty() || (it + 1 != args.end() && *(it + 1) == value));
  };
  const YAML::Node services = YAML::Load(RenderCompose(c))["services"];
  const auto fusion = services["fusion"]["command"].as<std::vector<std::string>>();
  EXPECT_TRUE(has(fusion, "--fit", ""));
  EXPECT_TRUE(has(fusion, "--synthetic-total", "gestures"));
  for (int i = 0; i < 6; ++i) {
    const YAML::Node edge = services["edge-" + std::to_string(i)];
    ASSERT_TRUE(edge) << i;
    EXPECT_FALSE(edge["volumes"].size() > 1) << "a synthetic rig mounts no data";
    const auto args = edge["command"].as<std::vector<std::string>>();
    EXPECT_TRUE(has(args, "--parts", "sync")) << i;
    EXPECT_TRUE(has(args, "--skeleton-deadline-ms", "40")) << i;
    EXPECT_TRUE(has(args, "--synthetic-total", "gestures")) << i;
  }
  const std::vector<YAML::Node> docs = YAML::LoadAll(RenderKubernetes(c));
  int edges = 0;
  for (const YAML::Node& d : docs) {
    if (d["kind"].as<std::string>() != "Deployment") continue;
    const auto command = d["spec"]["template"]["spec"]["containers"][0]["command"].as<std::vector<std::string>>();
    const bool is_fusion = command[0].find("tcap-fusion") != std::string::npos;
    EXPECT_EQ(has(command, "--fit", ""), is_fusion);
    EXPECT_EQ(has(command, "--parts", "sync"), !is_fusion);
    edges += !is_fusion;
  }
  EXPECT_EQ(edges, 6);
}

// Containers share no start signal: the edges take the rig's start from TCAP_START_NS
// (compose: the deployer's environment; Kubernetes: an optional ConfigMap), never a baked 0.
TEST(ClusterRender, EdgesTakeTheirStartTimeFromTheEnvironment) {
  const ClusterConfig c = LoadClusterConfig(kRoot + "/orchestration/configs/synthetic-8.yaml");
  const YAML::Node services = YAML::Load(RenderCompose(c))["services"];
  for (int i = 0; i < 8; ++i) {
    const YAML::Node edge = services["edge-" + std::to_string(i)];
    const auto args = edge["command"].as<std::vector<std::string>>();
    EXPECT_EQ(std::find(args.begin(), args.end(), "--start-at-ns"), args.end()) << i;
    EXPECT_EQ(edge["environment"].as<std::vector<std::string>>(), std::vector<std::string>{"TCAP_START_NS"}) << i;
  }
  EXPECT_FALSE(services["fusion"]["environment"]);
  int edges = 0;
  for (const YAML::Node& d : YAML::LoadAll(RenderKubernetes(c))) {
    if (d["kind"].as<std::string>() != "Deployment") continue;
    const YAML::Node container = d["spec"]["template"]["spec"]["containers"][0];
    const auto command = container["command"].as<std::vector<std::string>>();
    EXPECT_EQ(std::find(command.begin(), command.end(), "--start-at-ns"), command.end());
    if (command[0].find("tcap-edge") == std::string::npos) continue;
    ++edges;
    const YAML::Node env = container["env"][0];
    EXPECT_EQ(env["name"].as<std::string>(), "TCAP_START_NS");
    EXPECT_EQ(env["valueFrom"]["configMapKeyRef"]["name"].as<std::string>(), "tcap-synthetic-8-start");
    EXPECT_TRUE(env["valueFrom"]["configMapKeyRef"]["optional"].as<bool>());
  }
  EXPECT_EQ(edges, 8);
}

// What the nodes read in a container is in the images: Prometheus from
// docker/Dockerfile.prometheus, three.js and the detector networks where the Dockerfiles put them.
TEST(ClusterRender, ContainersUseTheImagesOwnPrometheusThreeAndModels) {
  ClusterConfig c = LoadClusterConfig(kRoot + "/orchestration/configs/synthetic-8.yaml");
  c.viewer = "0.0.0.0:8088";
  const YAML::Node services = YAML::Load(RenderCompose(c))["services"];
  EXPECT_EQ(services["prometheus"]["image"].as<std::string>(), "tcap-prometheus:latest");
  const auto fusion = services["fusion"]["command"].as<std::vector<std::string>>();
  const auto three = std::find(fusion.begin(), fusion.end(), "--viewer-three");
  ASSERT_NE(three, fusion.end());
  EXPECT_EQ(*(three + 1), "/opt/tcap/three");
  const std::string dockerfile = Slurp(kRoot + "/docker/Dockerfile.fusion");
  EXPECT_NE(dockerfile.find("/opt/tcap/three/build/"), std::string::npos);

  const ClusterConfig video = LoadClusterConfig(kRoot + "/orchestration/configs/pose2sim-single.yaml");
  const auto edge = YAML::Load(RenderCompose(video))["services"]["edge-cam01"]["command"].as<std::vector<std::string>>();
  const auto models = std::find(edge.begin(), edge.end(), "--models");
  ASSERT_NE(models, edge.end());
  EXPECT_EQ(*(models + 1), "/opt/tcap/models");
  EXPECT_NE(Slurp(kRoot + "/docker/Dockerfile.edge").find("/opt/tcap/models"), std::string::npos);
}

// Metrics listen on every interface inside a deployment, so scrapes need the token: a
// compose secret Prometheus reads too, a Kubernetes Secret; a secured rig mounts each
// node's folder and passes it to the node.
TEST(ClusterRender, MetricsNeedTheTokenAndSecurityFoldersAreMounted) {
  ClusterConfig c = LoadClusterConfig(kRoot + "/orchestration/configs/synthetic-8.yaml");
  c.security = "/srv/rig-security";
  const YAML::Node compose = YAML::Load(RenderCompose(c));
  const YAML::Node fusion = compose["services"]["fusion"];
  const auto args = fusion["command"].as<std::vector<std::string>>();
  auto after = [](const std::vector<std::string>& a, const std::string& flag) {
    const auto it = std::find(a.begin(), a.end(), flag);
    return it == a.end() || it + 1 == a.end() ? std::string() : *(it + 1);
  };
  EXPECT_EQ(after(args, "--metrics"), "0.0.0.0:9464");
  EXPECT_EQ(after(args, "--metrics-token-file"), "/run/secrets/metrics_token");
  EXPECT_EQ(after(args, "--security"), "/etc/tcap/security/fusion");
  EXPECT_EQ(fusion["secrets"][0].as<std::string>(), "metrics_token");
  EXPECT_EQ(compose["secrets"]["metrics_token"]["file"].as<std::string>(), "./secrets/metrics_token");
  EXPECT_EQ(compose["services"]["prometheus"]["ports"][0].as<std::string>(), "127.0.0.1:9090:9090");
  const YAML::Node prometheus = YAML::Load(compose["configs"]["prometheus"]["content"].as<std::string>());
  EXPECT_EQ(prometheus["scrape_configs"][0]["basic_auth"]["password_file"].as<std::string>(),
            "/run/secrets/metrics_token");
  const auto edge_volumes = compose["services"]["edge-3"]["volumes"].as<std::vector<std::string>>();
  EXPECT_NE(std::find(edge_volumes.begin(), edge_volumes.end(), "/srv/rig-security/edge-3:/etc/tcap/security/edge-3:ro"),
            edge_volumes.end());

  int secured = 0;
  for (const YAML::Node& d : YAML::LoadAll(RenderKubernetes(c))) {
    if (d["kind"].as<std::string>() != "Deployment") continue;
    const YAML::Node pod = d["spec"]["template"]["spec"];
    const auto command = pod["containers"][0]["command"].as<std::vector<std::string>>();
    const std::string node = pod["containers"][0]["name"].as<std::string>();
    EXPECT_EQ(after(command, "--security"), "/etc/tcap/security/" + node);
    for (const YAML::Node& v : pod["volumes"]) {
      if (v["name"].as<std::string>() == "security") {
        EXPECT_EQ(v["secret"]["secretName"].as<std::string>(), "tcap-synthetic-8-security-" + node);
        ++secured;
      }
    }
    if (node == "fusion") {
      EXPECT_EQ(after(command, "--metrics-token-file"), "/etc/tcap/metrics/token");
    }
  }
  EXPECT_EQ(secured, 9);
}

// Paths are not plain tokens (they may hold quotes, spaces or newlines): the emitter
// quotes them, so a path reaches the node command exactly and adds no key.
TEST(ClusterRender, AHostilePathStaysOneQuotedArgument) {
  ClusterConfig c = LoadClusterConfig(kRoot + "/orchestration/configs/shelf-replay.yaml");
  const std::string hostile = "/data/x\"]\n    privileged: true\n    command: [\"sh";
  c.cameras[0].source.detections = hostile;
  const YAML::Node service = YAML::Load(RenderCompose(c))["services"]["edge-" + c.cameras[0].id];
  EXPECT_FALSE(service["privileged"]);
  const auto args = service["command"].as<std::vector<std::string>>();
  EXPECT_NE(std::find(args.begin(), args.end(), hostile), args.end());
  for (const YAML::Node& d : YAML::LoadAll(RenderKubernetes(c))) {
    if (d["kind"].as<std::string>() == "Deployment") {
      EXPECT_FALSE(d["spec"]["template"]["spec"]["privileged"]);
    }
  }
}

}  // namespace
}  // namespace tcap
