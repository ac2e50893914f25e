// How an opened gateway (pipeline.h: registry, gate, signer, pipeline) becomes the HTTP server's
// dependencies. One place, used by `hanctl serve`, bench_gateway and the tests that start a real server,
// so what the server can reach (co-signer routes, the signer's count for /metrics, /healthz's address) is
// the same everywhere.
#pragma once

#include "han/gateway/http/server.h"
#include "han/gateway/pipeline.h"

namespace han::gateway::http {

/// The HTTP layer's view of the pipeline: every episode decision stays in `p`. A co-signer takes work
/// only from its leader (cosign routes) and signs no checkpoint of its own; a leader or single oracle
/// takes episodes and makes checkpoints. `p` must outlive every use of the result.
EpisodeBackend episode_backend(const Pipeline& p);

/// Everything `Server::start` needs, from an opened gateway and its server section. `handle` must outlive
/// the server.
ServerDeps server_deps(const ServerConfig& config, const GatewayHandle& handle);

}  // namespace han::gateway::http
