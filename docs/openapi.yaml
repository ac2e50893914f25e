openapi: 3.0.3
info:
  title: Humanoid Network Oracle Gateway
  version: 0.1.0
  description: |
    Re-runs the physics gate on scored motion episodes, signs EIP-712 attestations, appends them to an
    RFC 6962 log and keeps the veHAN, Motion Credit and eligibility ledgers (claims hard-disabled).
    Every error is `{error, detail, field}`; 429/503 carry `Retry-After`. Authenticated endpoints take
    `Authorization: Bearer <API key>` (`hanctl apikey create --data-dir DIR --role ROLE`); an `admin` key
    passes every role check. The log, attestations, checkpoints and validator info are public.
    A key over its rate limit is answered 429 `rate_limited` from the request's header, before the body is
    read (each request of a key costs one token; a refused body still to come closes the connection).
    Every GET path also answers HEAD (RFC 9110 §9.3.2): the GET answer's status and headers, Content-Length
    that of the GET body, and no body; any other method on a known path is 405 `method_not_allowed`
    with an `Allow` header listing the path's methods.
servers:
  - url: http://127.0.0.1:8740
components:
  securitySchemes:
    apiKey: {type: http, scheme: bearer, description: "roles: ingest, indexer, auditor, admin; the scheme in any case (bearer, BEARER)"}
  headers:
    RetryAfter: {description: seconds to wait, schema: {type: integer}}
  schemas:
    Error:
      type: object
      required: [error, detail, field]
      properties:
        error: {type: string, description: "stable code, e.g. missing_field, invalid_field, unauthorized, forbidden, rate_limited, queue_full, client_queue_full, shutting_down, too_many_connections, too_many_connections_per_ip, unknown_field, body_too_large, headers_too_large, not_found, method_not_allowed, claims_disabled, device_not_bound, invalid_submission_signature, episode_hash_mismatch"}
        detail: {type: string}
        field: {type: string, description: "the offending input path (e.g. motionCsv.frames[3].joints[2], Authorization, index); empty when none"}
    Address: {type: string, pattern: "^0x[0-9a-fA-F]{40}$"}
    Bytes32: {type: string, pattern: "^0x[0-9a-fA-F]{64}$"}
    Signature: {type: string, pattern: "^0x[0-9a-fA-F]{130}$", description: "65 bytes r‖s‖v, v ∈ {27, 28}, low-s"}
    Wei: {type: string, pattern: "^(0|[1-9][0-9]*)$", description: uint256 as a decimal string}
    TypedData:
      type: object
      description: an eth_signTypedData_v4 document (types, primaryType, domain, message)
      required: [types, primaryType, domain, message]
      properties:
        types: {type: object}
        primaryType: {type: string}
        domain:
          type: object
          properties:
            name: {type: string, example: Humanoid Network Oracle}
            version: {type: string, example: "1"}
            chainId: {type: integer, example: 84532}
            verifyingContract: {$ref: "#/components/schemas/Address"}
        message: {type: object}
    Physics:
      type: object
      properties:
        survived: {type: boolean}
        trackedMs: {type: integer}
        mpjpeMicrometers: {type: integer}
        footSkateMicrometersPerSecond: {type: integer}
        residualBps: {type: integer}
        assistBps: {type: integer}
    InclusionProof:
      type: object
      description: the document of `hanctl log prove --index` (RFC 6962 audit path, leaf to root)
      properties:
        type: {type: string, enum: [inclusion]}
        leaf_index: {type: integer}
        tree_size: {type: integer}
        leaf_hash: {$ref: "#/components/schemas/Bytes32"}
        root: {$ref: "#/components/schemas/Bytes32"}
        proof: {type: array, items: {$ref: "#/components/schemas/Bytes32"}}
    ConsistencyProof:
      type: object
      description: the document of `hanctl log prove --from --to`
      properties:
        type: {type: string, enum: [consistency]}
        size1: {type: integer}
        size2: {type: integer}
        root1: {$ref: "#/components/schemas/Bytes32"}
        root2: {$ref: "#/components/schemas/Bytes32"}
        proof: {type: array, items: {$ref: "#/components/schemas/Bytes32"}}
    Attestation:
      type: object
      required: [typedData, signatures, digest, logIndex, inclusionProof, band, metrics]
      properties:
        typedData: {$ref: "#/components/schemas/TypedData"}
        signatures: {type: array, items: {$ref: "#/components/schemas/Signature"}, description: "one, or m of n oracle keys in quorum mode"}
        digest: {$ref: "#/components/schemas/Bytes32"}
        logIndex: {type: integer}
        inclusionProof: {$ref: "#/components/schemas/InclusionProof"}
        band: {type: integer, description: "0 reject, 1 reduced, 2 low, 3 C, 4 B, 5 A"}
        metrics: {$ref: "#/components/schemas/Physics"}
    Checkpoint:
      type: object
      required: [typedData, signatures, digest, treeSize, rootHash]
      properties:
        typedData: {$ref: "#/components/schemas/TypedData"}
        signatures: {type: array, items: {$ref: "#/components/schemas/Signature"}}
        digest: {$ref: "#/components/schemas/Bytes32"}
        treeSize: {type: integer}
        rootHash: {$ref: "#/components/schemas/Bytes32"}
    EpisodeRequest:
      type: object
      description: give exactly one of `motion` (SPEC §4.1 JSON) and `motionCsv` + `fps`
      required: [robot, task, contributor, capturedAt, submissionSignature, scores, diversity]
      additionalProperties: false
      properties:
        robot: {type: string, example: unitree_g1}
        task: {type: string, example: walk_forward}
        contributor: {$ref: "#/components/schemas/Address"}
        capturedAt: {type: integer, description: "Unix seconds; ≤ now + 5 min and not older than the configured age"}
        motion: {type: object, description: "SPEC §4.1 JSON motion (quaternion wxyz)"}
        motionCsv: {type: string, description: "LAFAN1→G1 CSV, no header: x,y,z,qx,qy,qz,qw, then the joints"}
        fps: {type: number, minimum: 10, maximum: 240}
        episodeHash: {$ref: "#/components/schemas/Bytes32"}
        submissionSignature: {$ref: "#/components/schemas/Signature"}
        scores: {type: object, additionalProperties: {type: number, minimum: 0, maximum: 1}, description: "the configured score names (default V1, V2, V3)"}
        diversity: {type: number, minimum: 0, maximum: 1}
        embedding: {type: array, items: {type: number}}
        physics: {type: object, description: "upstream physics numbers: only compared and flagged"}
        source: {type: string}
        embodiment: {type: string}
        scene: {type: string}
        taskDescription: {type: string}
    VeCreate:
      type: object
      required: [eventId, owner, amount, unlockTime, at]
      additionalProperties: false
      properties:
        eventId: {type: string, minLength: 1, maxLength: 256, description: "the chain event's id (txhash:logIndex); at most 256 bytes, no control characters"}
        owner: {$ref: "#/components/schemas/Address"}
        amount: {$ref: "#/components/schemas/Wei"}
        unlockTime: {type: integer, description: rounded down to a week}
        at: {type: integer, description: block timestamp}
    VeLock:
      type: object
      properties:
        owner: {$ref: "#/components/schemas/Address"}
        amount: {$ref: "#/components/schemas/Wei"}
        unlockTime: {type: integer}
        power: {$ref: "#/components/schemas/Wei"}
        at: {type: integer}
    Cosignature:
      type: object
      required: [signature, signer, digest]
      properties:
        signature: {$ref: "#/components/schemas/Signature"}
        signer: {$ref: "#/components/schemas/Address"}
        digest: {$ref: "#/components/schemas/Bytes32"}
    CosignRefusal:
      allOf:
        - {$ref: "#/components/schemas/Error"}
        - type: object
          properties:
            validatorId: {$ref: "#/components/schemas/Bytes32"}
            holds: {type: integer, description: "entries_missing: the leaves this co-signer holds"}
            limit: {type: integer, description: "too_many_entries: the most items the field may hold per request"}
            differences:
              type: array
              items: {type: object, properties: {field: {type: string}, leader: {}, cosigner: {}}}
  responses:
    Error:
      description: "an error {error, detail, field}"
      content: {application/json: {schema: {$ref: "#/components/schemas/Error"}}}
    Overload:
      description: "429 (this key's rate, checked before the body is read, or its queue share) / 503 (queue full, shutting down); on any path, before a byte is read: 503 too_many_connections, 429 too_many_connections_per_ip"
      headers: {Retry-After: {$ref: "#/components/headers/RetryAfter"}}
      content: {application/json: {schema: {$ref: "#/components/schemas/Error"}}}
paths:
  /v1/episodes:
    post:
      summary: Submit a scored episode; the gateway re-runs the gate, signs, logs and records eligibility
      security: [{apiKey: []}]
      description: "role ingest. Runs on the bounded validator pool. In quorum mode ([quorum] m > 1) the answer carries m or more `signatures` of distinct oracles; fewer than m co-signers agreeing is 503 quorum_not_met (the detail names each co-signer's refusal) and nothing is recorded."
      requestBody: {required: true, content: {application/json: {schema: {$ref: "#/components/schemas/EpisodeRequest"}}}}
      responses:
        "201": {description: accepted, content: {application/json: {schema: {$ref: "#/components/schemas/Attestation"}}}}
        "200": {description: "the same episode again: the same body, nothing new recorded", content: {application/json: {schema: {$ref: "#/components/schemas/Attestation"}}}}
        "400": {$ref: "#/components/responses/Error"}
        "401": {$ref: "#/components/responses/Error"}
        "403": {$ref: "#/components/responses/Error"}
        "409":
          description: "reservation_differs (field contributor, task, scores or diversity: this episodeHash was
            reserved with another), signing_conflict (a reservation from before schema 4 that no longer matches)"
          content: {application/json: {schema: {$ref: "#/components/schemas/Error"}}}
        "413": {$ref: "#/components/responses/Error"}
        "422":
          description: rejected by the gate
          content: {application/json: {schema: {type: object, properties: {error: {type: string, enum: [rejected]}, reasons: {type: array, items: {type: string}}}}}}
        "429": {$ref: "#/components/responses/Overload"}
        "503": {$ref: "#/components/responses/Overload"}
  /v1/validate:
    post:
      summary: Dry run of the gate (no attestation, nothing recorded)
      security: [{apiKey: []}]
      description: "role ingest or auditor; body: `motion` or `motionCsv` + `fps`, and `robot` (optional, checked); any other key, another episode field included, is 400 unknown_field (the dry run reads nothing else)"
      requestBody:
        required: true
        content:
          application/json:
            schema:
              type: object
              additionalProperties: false
              properties: {robot: {type: string}, motion: {type: object}, motionCsv: {type: string}, fps: {type: number}}
      responses:
        "200": {description: the gate's numbers and band, content: {application/json: {schema: {type: object}}}}
        "400": {$ref: "#/components/responses/Error"}
        "429": {$ref: "#/components/responses/Overload"}
        "503": {$ref: "#/components/responses/Overload"}
  /v1/attestations/{hash}:
    get:
      summary: The attestation of an episode, with an inclusion proof against the newest checkpoint
      parameters: [{name: hash, in: path, required: true, schema: {$ref: "#/components/schemas/Bytes32"}}]
      responses:
        "200": {description: the submit body, content: {application/json: {schema: {$ref: "#/components/schemas/Attestation"}}}}
        "400": {$ref: "#/components/responses/Error"}
        "404": {$ref: "#/components/responses/Error"}
  /v1/log/checkpoint:
    get:
      summary: The newest signed LogCheckpoint
      responses:
        "200": {description: checkpoint, content: {application/json: {schema: {$ref: "#/components/schemas/Checkpoint"}}}}
        "404": {$ref: "#/components/responses/Error"}
    post:
      summary: Sign a checkpoint of the current tree now (never two for one size)
      security: [{apiKey: []}]
      description: role admin
      responses:
        "200": {description: checkpoint, content: {application/json: {schema: {$ref: "#/components/schemas/Checkpoint"}}}}
        "201": {description: checkpoint, content: {application/json: {schema: {$ref: "#/components/schemas/Checkpoint"}}}}
        "401": {$ref: "#/components/responses/Error"}
        "403": {$ref: "#/components/responses/Error"}
  /v1/log/entries:
    get:
      summary: Leaves of the log (attestation digests)
      parameters:
        - {name: start, in: query, schema: {type: integer, default: 0}}
        - {name: count, in: query, schema: {type: integer, default: 100, maximum: 1000}}
      responses:
        "200":
          description: entries
          content:
            application/json:
              schema:
                type: object
                properties:
                  treeSize: {type: integer}
                  start: {type: integer}
                  entries: {type: array, items: {type: object, properties: {index: {type: integer}, digest: {$ref: "#/components/schemas/Bytes32"}, leafHash: {$ref: "#/components/schemas/Bytes32"}}}}
        "400": {$ref: "#/components/responses/Error"}
  /v1/log/proof/inclusion:
    get:
      summary: Inclusion proof of leaf `index` in the tree of `size` leaves (default the current size)
      parameters:
        - {name: index, in: query, required: true, schema: {type: integer}}
        - {name: size, in: query, schema: {type: integer}}
      responses:
        "200": {description: proof, content: {application/json: {schema: {$ref: "#/components/schemas/InclusionProof"}}}}
        "400": {$ref: "#/components/responses/Error"}
  /v1/log/proof/consistency:
    get:
      summary: Consistency proof between tree sizes `from` and `to`
      parameters:
        - {name: from, in: query, required: true, schema: {type: integer, minimum: 1}}
        - {name: to, in: query, required: true, schema: {type: integer}}
      responses:
        "200": {description: proof, content: {application/json: {schema: {$ref: "#/components/schemas/ConsistencyProof"}}}}
        "400": {$ref: "#/components/responses/Error"}
  /v1/devices:
    post:
      summary: Bind a capture device to a contributor (one device, one contributor, once)
      security: [{apiKey: []}]
      description: "role ingest. `typedData` is a DeviceBinding under the gateway's domain, signed by the contributor."
      requestBody:
        required: true
        content:
          application/json:
            schema:
              type: object
              required: [typedData, signature]
              additionalProperties: false
              properties:
                typedData: {$ref: "#/components/schemas/TypedData"}
                signature: {$ref: "#/components/schemas/Signature"}
      responses:
        "201": {description: bound, content: {application/json: {schema: {type: object, properties: {device: {$ref: "#/components/schemas/Address"}, contributor: {$ref: "#/components/schemas/Address"}, boundAt: {type: integer}}}}}}
        "200": {description: the same binding again}
        "400": {$ref: "#/components/responses/Error"}
        "401": {$ref: "#/components/responses/Error"}
        "409": {$ref: "#/components/responses/Error"}
  /v1/vehan/locks:
    post:
      summary: Mirror a VotingEscrow create_lock event (indexer); a replayed eventId is a no-op
      security: [{apiKey: []}]
      requestBody: {required: true, content: {application/json: {schema: {$ref: "#/components/schemas/VeCreate"}}}}
      responses: &veResponses
        "200": {description: the lock after the event, content: {application/json: {schema: {$ref: "#/components/schemas/VeLock"}}}}
        "400": {$ref: "#/components/responses/Error"}
        "409": {$ref: "#/components/responses/Error"}
  /v1/vehan/locks/increase:
    post:
      summary: Mirror increase_amount (body eventId, owner, amount, at; no other key)
      security: [{apiKey: []}]
      requestBody: {required: true, content: {application/json: {schema: {type: object}}}}
      responses: *veResponses
  /v1/vehan/locks/extend:
    post:
      summary: Mirror increase_unlock_time (body eventId, owner, unlockTime, at; no other key)
      security: [{apiKey: []}]
      requestBody: {required: true, content: {application/json: {schema: {type: object}}}}
      responses: *veResponses
  /v1/vehan/locks/withdraw:
    post:
      summary: Mirror withdraw (body eventId, owner, at; no other key)
      security: [{apiKey: []}]
      requestBody: {required: true, content: {application/json: {schema: {type: object}}}}
      responses: *veResponses
  /v1/vehan/{address}:
    get:
      summary: A veHAN lock and its power now (or at `at`)
      security: [{apiKey: []}]
      parameters:
        - {name: address, in: path, required: true, schema: {$ref: "#/components/schemas/Address"}}
        - {name: at, in: query, schema: {type: integer}}
      responses:
        "200": {description: lock, content: {application/json: {schema: {$ref: "#/components/schemas/VeLock"}}}}
        "400": {$ref: "#/components/responses/Error"}
  /v1/credits/purchases:
    post:
      summary: Mirror a Motion Credit purchase (indexer); a replayed eventId answers 200 with replay true
      security: [{apiKey: []}]
      requestBody:
        required: true
        content:
          application/json:
            schema:
              type: object
              required: [eventId, buyer, hanAmount, at]
              additionalProperties: false
              properties:
                eventId: {type: string, minLength: 1, maxLength: 256}
                buyer: {$ref: "#/components/schemas/Address"}
                hanAmount: {$ref: "#/components/schemas/Wei"}
                at: {type: integer}
      responses:
        "201": {description: "receipt {credits, epoch, routed {pool: wei}, replay}"}
        "200": {description: replay}
        "400": {$ref: "#/components/responses/Error"}
  /v1/credits/{address}:
    get:
      summary: "Capacity this epoch {epoch, baseCapacity, credits, used, available} and totals {creditsBought, hanSpent, hanBurned, hanSunk}"
      security: [{apiKey: []}]
      parameters: [{name: address, in: path, required: true, schema: {$ref: "#/components/schemas/Address"}}]
      responses:
        "200": {description: capacity and totals}
        "400": {$ref: "#/components/responses/Error"}
  /v1/eligibility/{address}:
    get:
      summary: "Eligibility records {contributor, claimable: false, totalWeight, records[]} (future reward weight, never claimable)"
      security: [{apiKey: []}]
      parameters: [{name: address, in: path, required: true, schema: {$ref: "#/components/schemas/Address"}}]
      responses:
        "200": {description: records}
        "400": {$ref: "#/components/responses/Error"}
  /v1/cosign/attestation:
    post:
      summary: "Co-signer mode (`hanctl serve --cosigner`): the quorum leader's proposed attestation, re-derived here before it is signed"
      security: [{apiKey: []}]
      description: |
        Internal, between oracle nodes (docs/chain.md "Quorum"); role ingest (the co-signer's key, held by its leader
        in `quorum.cosigners[].key_file`). The co-signer re-parses and re-hashes `episode`, checks its provenance
        as the leader does (SPEC §2 step 3, with its own clock: the submissionSignature must recover to a device that
        `deviceBinding` — the contributor-signed binding from the leader's registry — or its own registry binds to
        exactly `episode.contributor`; 401 invalid_submission_signature / invalid_binding_signature, 403
        device_not_bound, device_contributor_mismatch, captured_in_future, capture_too_old, nothing recorded),
        records that binding once it signs, re-runs its own gate,
        recomputes Q (taking only `novelty` from the leader), rebuilds the MotionAttestation with the leader's
        timestamp and signs only when its digest equals `digest`; its own signing record never holds two digests
        for one episodeHash. Runs on the validator pool.
      requestBody:
        required: true
        content:
          application/json:
            schema:
              type: object
              required: [episode, deviceBinding, attestation, digest]
              properties:
                episode: {$ref: "#/components/schemas/EpisodeRequest"}
                deviceBinding:
                  type: object
                  description: "the episode's device binding as POST /v1/devices takes it: a DeviceBinding and the contributor's signature"
                  required: [typedData, signature]
                  properties:
                    typedData: {$ref: "#/components/schemas/TypedData"}
                    signature: {type: string}
                attestation: {$ref: "#/components/schemas/TypedData"}
                digest: {$ref: "#/components/schemas/Bytes32"}
                novelty: {type: number, nullable: true, minimum: 0, maximum: 1}
      responses:
        "200": {description: signed, content: {application/json: {schema: {$ref: "#/components/schemas/Cosignature"}}}}
        "400": {$ref: "#/components/responses/Error"}
        "401": {$ref: "#/components/responses/Error"}
        "403": {$ref: "#/components/responses/Error"}
        "409":
          description: "attestation_differs (with differences and this node's validatorId), signing_conflict, timestamp_skew, device_already_bound"
          content: {application/json: {schema: {$ref: "#/components/schemas/CosignRefusal"}}}
        "503": {$ref: "#/components/responses/Overload"}
  /v1/cosign/checkpoint:
    post:
      summary: "Co-signer mode: the leader's reserved LogCheckpoint and the log entries it covers"
      security: [{apiKey: []}]
      description: |
        Internal, role ingest. `entries` are the leaf data (attestation digests) from index `start` to the
        checkpoint's treeSize. The co-signer compares them with its own copy of the log (the leaves of every
        checkpoint it signed before; a difference is log_fork), recomputes the RFC 6962 root and signs only
        when it equals rootHash; the new leaves are stored (fsync) before it signs. One checkpoint per tree size.
        At most quorum.page_entries (default 4096) entries: a larger gap goes first in pages to
        POST /v1/cosign/entries, and this request carries the last one.
      requestBody:
        required: true
        content:
          application/json:
            schema:
              type: object
              required: [checkpoint, digest, start, entries]
              properties:
                checkpoint: {$ref: "#/components/schemas/TypedData"}
                digest: {$ref: "#/components/schemas/Bytes32"}
                start: {type: integer, minimum: 0}
                entries: {type: array, items: {$ref: "#/components/schemas/Bytes32"}}
      responses:
        "200": {description: signed, content: {application/json: {schema: {$ref: "#/components/schemas/Cosignature"}}}}
        "400": {$ref: "#/components/responses/Error"}
        "401": {$ref: "#/components/responses/Error"}
        "409":
          description: "checkpoint_differs (rootHash), log_fork, entries_missing (with `holds`: the leaves it has; ask again from there), signing_conflict, timestamp_skew"
          content: {application/json: {schema: {$ref: "#/components/schemas/CosignRefusal"}}}
        "413":
          description: "too_many_entries (field entries, with `limit`: the most entries one request may carry); body_too_large"
          content: {application/json: {schema: {$ref: "#/components/schemas/CosignRefusal"}}}
        "503": {$ref: "#/components/responses/Overload"}
  /v1/cosign/entries:
    post:
      summary: "Co-signer mode: one page of the log entries of the leader's reserved LogCheckpoint, before the checkpoint itself"
      security: [{apiKey: []}]
      description: |
        Internal, role ingest, on the validator pool. `entries` are the leaf data from index `start` (at most
        quorum.page_entries, at least one, ending at or before the checkpoint's treeSize); `consistency` is the
        RFC 6962 consistency proof from size start + len(entries) to treeSize. The overlap with the leaves it
        holds must agree (log_fork). The co-signer computes the root over its own leaves plus the page and
        appends the page (fsync) only when the proof shows that tree a prefix of rootHash; it signs nothing
        here (POST /v1/cosign/checkpoint does, over the root it computes). A page it already holds is
        answered with where it is.
      requestBody:
        required: true
        content:
          application/json:
            schema:
              type: object
              required: [checkpoint, digest, start, entries, consistency]
              properties:
                checkpoint: {$ref: "#/components/schemas/TypedData"}
                digest: {$ref: "#/components/schemas/Bytes32"}
                start: {type: integer, minimum: 0}
                entries: {type: array, minItems: 1, items: {$ref: "#/components/schemas/Bytes32"}}
                consistency: {type: array, maxItems: 128, items: {$ref: "#/components/schemas/Bytes32"}}
      responses:
        "200":
          description: "stored (or held already): the leaves it now holds; the leader goes on from `holds`"
          content:
            application/json:
              schema:
                type: object
                required: [holds, treeSize]
                properties:
                  holds: {type: integer, description: "the leaves this co-signer holds durably"}
                  treeSize: {type: integer, description: "the checkpoint's treeSize"}
        "400": {$ref: "#/components/responses/Error"}
        "401": {$ref: "#/components/responses/Error"}
        "409":
          description: "checkpoint_differs (rootHash: the page and its proof are not a prefix of the leader's tree; nothing stored), log_fork, entries_missing (with `holds`), signing_conflict"
          content: {application/json: {schema: {$ref: "#/components/schemas/CosignRefusal"}}}
        "413":
          description: "too_many_entries (field entries or consistency, with `limit`); body_too_large"
          content: {application/json: {schema: {$ref: "#/components/schemas/CosignRefusal"}}}
        "503": {$ref: "#/components/responses/Overload"}
  /v1/claims:
    post:
      summary: Reward claims are hard-disabled
      responses:
        "403": {description: "always {error: claims_disabled}", content: {application/json: {schema: {$ref: "#/components/schemas/Error"}}}}
  /v1/validator:
    get:
      summary: "The validatorId and its parts {validatorId, validatorVersion, mujocoVersion, robot, modelKeccak, params}"
      responses:
        "200": {description: validator identity}
  /healthz:
    get:
      summary: "Liveness {status, logSize, oracle, domain}; 503 while shutting down"
      responses:
        "200": {description: up}
        "503": {description: draining}
  /metrics:
    get:
      summary: Prometheus text (requests by route and status, latency, episodes by band, MPJPE and foot-skate histograms, queue depth, validator seconds, log size, signatures made)
      responses:
        "200": {description: text/plain; version=0.0.4}
