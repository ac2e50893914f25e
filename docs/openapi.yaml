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
    (field `method`) with an `Allow` header listing the path's methods (e.g. `GET, HEAD`), which the detail
    repeats; an unknown path is 404 `not_found` (field `path`, no `Allow`).
    Any request: a body over `server.max_body_bytes` is 413 `body_too_large` (field `body`, from
    Content-Length, before the body is read), headers over `server.max_header_bytes` 431
    `headers_too_large`, an unreadable request 400 `bad_request`; a connection beyond
    `server.max_connections` is answered 503 `too_many_connections` (Retry-After 1) and closed. A handler
    failure is 500 `internal_error`. Work on the validator pool (episodes, validate, checkpoint signing,
    co-signing) is refused 429 `client_queue_full` (this key's share) or 503 `queue_full` /
    `shutting_down`.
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
        error: {type: string, description: "stable code, e.g. missing_field, invalid_field, invalid_json, json_too_deep, json_duplicate_key, unknown_field, unauthorized, forbidden, rate_limited, queue_full, client_queue_full, shutting_down, too_many_connections, too_many_connections_per_ip, body_too_large, headers_too_large, bad_request, not_found, method_not_allowed, not_ready, db_busy, internal_error, claims_disabled, device_not_bound, invalid_submission_signature, episode_hash_mismatch, cosigner_mode, quorum_not_met"}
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
        checkpoint:
          allOf: [{$ref: "#/components/schemas/Checkpoint"}]
          description: "GET /v1/attestations/{hash} only, when the newest checkpoint covers the entry: that checkpoint,
            which inclusionProof leads to (otherwise, and in POST /v1/episodes answers, the proof is against the tree
            of logIndex + 1 leaves and there is no checkpoint)"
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
      description: give exactly one of `motion` (SPEC §4.1 JSON) and `motionCsv` (with `fps`, default 30)
      required: [robot, task, contributor, capturedAt, submissionSignature, scores, diversity]
      additionalProperties: false
      properties:
        robot: {type: string, example: unitree_g1}
        task: {type: string, example: walk_forward}
        contributor: {$ref: "#/components/schemas/Address"}
        capturedAt: {type: integer, description: "Unix seconds; ≤ now + 5 min and not older than the configured age"}
        motion: {type: object, description: "SPEC §4.1 JSON motion (quaternion wxyz)"}
        motionCsv: {type: string, description: "LAFAN1→G1 CSV, no header: x,y,z,qx,qy,qz,qw, then the joints"}
        fps: {type: number, minimum: 10, maximum: 240, default: 30, description: "frame rate of `motionCsv` (SPEC §4.1: 30 fps unless told); a given fps must be a number in range. A JSON motion carries its own (a top-level fps is refused)"}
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
    DeviceBound:
      type: object
      required: [device, contributor, boundAt]
      properties:
        device: {$ref: "#/components/schemas/Address"}
        contributor: {$ref: "#/components/schemas/Address"}
        boundAt: {type: integer}
    VeLock:
      type: object
      properties:
        owner: {$ref: "#/components/schemas/Address"}
        amount: {$ref: "#/components/schemas/Wei"}
        unlockTime: {type: integer}
        power: {$ref: "#/components/schemas/Wei"}
        at: {type: integer}
    CreditReceipt:
      type: object
      required: [credits, epoch, routed, replay]
      properties:
        credits: {type: integer}
        epoch: {type: integer}
        routed: {type: object, additionalProperties: {$ref: "#/components/schemas/Wei"}, description: "wei routed to each pool, by pool name"}
        replay: {type: boolean}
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
    Rejected:
      type: object
      description: the physics gate's band 0 (SPEC §2 step 7), recorded with its reasons; no attestation, no eligibility
      required: [error, detail, field, reasons, band, metrics]
      properties:
        error: {type: string, enum: [rejected]}
        detail: {type: string}
        field: {type: string, enum: [motion]}
        reasons: {type: array, items: {}, description: "the gate's reasons (objects), or reason codes"}
        band: {type: integer, enum: [0]}
        metrics: {$ref: "#/components/schemas/Physics"}
    GateRun:
      type: object
      description: a dry run of the gate (POST /v1/validate)
      required: [episodeHash, validatorId, band, bandName, reasons, metrics, gate]
      properties:
        episodeHash: {$ref: "#/components/schemas/Bytes32"}
        validatorId: {$ref: "#/components/schemas/Bytes32"}
        band: {type: integer, description: "0 reject … 5 A"}
        bandName: {type: string}
        reasons: {type: array, items: {type: object}}
        metrics: {$ref: "#/components/schemas/Physics"}
        gate: {type: object, description: "every gate metric (`hanctl validate --json` without wall_seconds)"}
    Health:
      type: object
      required: [status, logSize, oracle, domain]
      properties:
        status: {type: string, enum: [ok, draining, db_unavailable]}
        logSize: {type: integer}
        oracle: {$ref: "#/components/schemas/Address"}
        domain: {type: object, description: "the EIP-712 domain every signature is made under"}
  responses:
    Error:
      description: "an error {error, detail, field}"
      content: {application/json: {schema: {$ref: "#/components/schemas/Error"}}}
    Unauthorized:
      description: "unauthorized: no `Authorization: Bearer` key, or an unknown or revoked one (field Authorization)"
      content: {application/json: {schema: {$ref: "#/components/schemas/Error"}}}
    Forbidden:
      description: "forbidden: the key's role may not use this endpoint (field Authorization)"
      content: {application/json: {schema: {$ref: "#/components/schemas/Error"}}}
    TooLarge:
      description: "body_too_large: the body exceeds server.max_body_bytes (field body)"
      content: {application/json: {schema: {$ref: "#/components/schemas/Error"}}}
    NotReady:
      description: "not_ready: this part of the gateway is not loaded (Retry-After); db_busy"
      headers: {Retry-After: {$ref: "#/components/headers/RetryAfter"}}
      content: {application/json: {schema: {$ref: "#/components/schemas/Error"}}}
    CosignOverload:
      description: "429 client_queue_full (the leader's key has its share of the validator pool; these routes take no
        rate-limit token) / 503 queue_full, shutting_down, not_ready (this gateway is not a co-signer: hanctl serve --cosigner)"
      headers: {Retry-After: {$ref: "#/components/headers/RetryAfter"}}
      content: {application/json: {schema: {$ref: "#/components/schemas/Error"}}}
    Overload:
      description: "429 rate_limited (this key's rate, checked before the body is read) or client_queue_full (its share of the validator pool) / 503 queue_full, shutting_down (and on the routes that have them not_ready, db_busy, quorum_not_met); on any path, before a byte is read: 503 too_many_connections, 429 too_many_connections_per_ip"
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
        "401":
          description: "unauthorized (the API key), invalid_submission_signature (SPEC §2 step 3)"
          content: {application/json: {schema: {$ref: "#/components/schemas/Error"}}}
        "403":
          description: "forbidden (the key's role), device_not_bound, device_contributor_mismatch, captured_in_future, capture_too_old"
          content: {application/json: {schema: {$ref: "#/components/schemas/Error"}}}
        "409":
          description: "reservation_differs (field contributor, task, scores or diversity: this episodeHash was
            reserved with another), signing_conflict (a reservation from before schema 4 that no longer matches),
            cosigner_mode (a co-signer takes episodes only from its leader)"
          content: {application/json: {schema: {$ref: "#/components/schemas/Error"}}}
        "413": {$ref: "#/components/responses/TooLarge"}
        "422":
          description: rejected by the gate (band 0), with the gate's numbers
          content: {application/json: {schema: {$ref: "#/components/schemas/Rejected"}}}
        "429": {$ref: "#/components/responses/Overload"}
        "503": {$ref: "#/components/responses/Overload"}
  /v1/validate:
    post:
      summary: Dry run of the gate (no attestation, nothing recorded)
      security: [{apiKey: []}]
      description: "role ingest or auditor. Body: `motion`, or `motionCsv` with `fps` (default 30), as in
        POST /v1/episodes, and `robot` (optional: when given, it must be this gateway's); any other key, another
        episode field included, is 400 unknown_field (the dry run reads nothing else). A rejected motion is 200
        with band 0 (nothing is recorded). Runs on the bounded validator pool."
      requestBody:
        required: true
        content:
          application/json:
            schema:
              type: object
              additionalProperties: false
              properties:
                motion: {type: object, description: "SPEC §4.1 JSON motion"}
                motionCsv: {type: string}
                fps: {type: number, minimum: 10, maximum: 240, default: 30}
                robot: {type: string}
      responses:
        "200": {description: the gate's numbers and band, content: {application/json: {schema: {$ref: "#/components/schemas/GateRun"}}}}
        "400": {$ref: "#/components/responses/Error"}
        "401": {$ref: "#/components/responses/Unauthorized"}
        "403": {$ref: "#/components/responses/Forbidden"}
        "413": {$ref: "#/components/responses/TooLarge"}
        "429": {$ref: "#/components/responses/Overload"}
        "500": {description: "gate_failed: the gate could not run the motion (a MuJoCo error)", content: {application/json: {schema: {$ref: "#/components/schemas/Error"}}}}
        "503": {$ref: "#/components/responses/Overload"}
  /v1/attestations/{hash}:
    get:
      summary: The attestation of an episode, with an inclusion proof against the newest checkpoint
      description: "The submit body, plus `checkpoint` (the newest signed LogCheckpoint) when that checkpoint
        covers the entry: `inclusionProof` is then against its tree size and root. An entry newer than every
        checkpoint has no `checkpoint` and its proof is against the tree of logIndex + 1 leaves."
      parameters: [{name: hash, in: path, required: true, schema: {$ref: "#/components/schemas/Bytes32"}}]
      responses:
        "200": {description: the attestation, content: {application/json: {schema: {$ref: "#/components/schemas/Attestation"}}}}
        "400": {description: "invalid_field (episodeHash: not 0x + 32 bytes of hex)", content: {application/json: {schema: {$ref: "#/components/schemas/Error"}}}}
        "404": {description: "not_found (no attestation for this episodeHash)", content: {application/json: {schema: {$ref: "#/components/schemas/Error"}}}}
        "503": {$ref: "#/components/responses/NotReady"}
  /v1/log/checkpoint:
    get:
      summary: The newest signed LogCheckpoint
      responses:
        "200": {description: checkpoint, content: {application/json: {schema: {$ref: "#/components/schemas/Checkpoint"}}}}
        "404": {description: "not_found: no checkpoint has been signed yet", content: {application/json: {schema: {$ref: "#/components/schemas/Error"}}}}
        "503": {$ref: "#/components/responses/NotReady"}
    post:
      summary: Sign a checkpoint of the current tree now (never two for one size)
      security: [{apiKey: []}]
      description: "role admin. 200 with the checkpoint of the current tree size: the one just signed, or the one
        already signed for this size (the same body again). Runs on the validator pool: with a quorum it waits on
        the co-signers, up to quorum.timeout_ms."
      responses:
        "200": {description: checkpoint, content: {application/json: {schema: {$ref: "#/components/schemas/Checkpoint"}}}}
        "401": {$ref: "#/components/responses/Unauthorized"}
        "403": {$ref: "#/components/responses/Forbidden"}
        "409": {description: "cosigner_mode: a co-signer signs only its leader's checkpoints", content: {application/json: {schema: {$ref: "#/components/schemas/Error"}}}}
        "429": {$ref: "#/components/responses/Overload"}
        "503": {$ref: "#/components/responses/Overload"}
  /v1/log/checkpoints:
    get:
      summary: Every signed LogCheckpoint, oldest first, a page at a time (what an auditor checks, with the consistency proofs between)
      parameters:
        - {name: start, in: query, schema: {type: integer, default: 0}, description: "the first checkpoint's position, 0 = the oldest (beyond the last: an empty page)"}
        - {name: count, in: query, schema: {type: integer, default: 100, maximum: 1000}}
      responses:
        "200":
          description: a page of checkpoints
          content:
            application/json:
              schema:
                type: object
                required: [total, start, checkpoints]
                properties:
                  total: {type: integer, description: "how many checkpoints are signed in all"}
                  start: {type: integer}
                  checkpoints: {type: array, items: {$ref: "#/components/schemas/Checkpoint"}}
        "400": {description: "invalid_field (start, count: not an unsigned integer; count over 1000)", content: {application/json: {schema: {$ref: "#/components/schemas/Error"}}}}
  /v1/log/entries:
    get:
      summary: Leaves of the log (attestation digests)
      parameters:
        - {name: start, in: query, schema: {type: integer, default: 0}}
        - {name: count, in: query, schema: {type: integer, default: 100, maximum: 1000}}
        - {name: attestations, in: query, schema: {type: string, enum: ["true", "1"]}, description: "each entry with the stored attestation it stands for (what an auditor recomputes the leaf from); any other value or none: without"}
      responses:
        "200":
          description: entries
          content:
            application/json:
              schema:
                type: object
                required: [treeSize, start, entries]
                properties:
                  treeSize: {type: integer}
                  start: {type: integer}
                  entries:
                    type: array
                    items:
                      type: object
                      required: [index, digest, leafHash]
                      properties:
                        index: {type: integer}
                        digest: {$ref: "#/components/schemas/Bytes32"}
                        leafHash: {$ref: "#/components/schemas/Bytes32"}
                        attestation:
                          type: object
                          nullable: true
                          description: "?attestations=true only: the MotionAttestation as typed data and its signatures (null when none is stored for the leaf)"
                          properties:
                            typedData: {$ref: "#/components/schemas/TypedData"}
                            signatures: {type: array, items: {$ref: "#/components/schemas/Signature"}}
        "400": {description: "invalid_field (start, count), index_out_of_range (start beyond the tree size)", content: {application/json: {schema: {$ref: "#/components/schemas/Error"}}}}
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
        "201": {description: bound, content: {application/json: {schema: {$ref: "#/components/schemas/DeviceBound"}}}}
        "200": {description: "the device was bound already: the same body", content: {application/json: {schema: {$ref: "#/components/schemas/DeviceBound"}}}}
        "400": {$ref: "#/components/responses/Error"}
        "401":
          description: "unauthorized (the API key), invalid_binding_signature (field signature)"
          content: {application/json: {schema: {$ref: "#/components/schemas/Error"}}}
        "403": {$ref: "#/components/responses/Forbidden"}
        "409": {description: "device_already_bound (to another contributor; field device)", content: {application/json: {schema: {$ref: "#/components/schemas/Error"}}}}
        "413": {$ref: "#/components/responses/TooLarge"}
        "429": {$ref: "#/components/responses/Overload"}
  /v1/vehan/locks:
    post:
      summary: Mirror a VotingEscrow create_lock event (indexer); a replayed eventId is a no-op
      security: [{apiKey: []}]
      description: role indexer
      requestBody: {required: true, content: {application/json: {schema: {$ref: "#/components/schemas/VeCreate"}}}}
      responses: &veResponses
        "200": {description: the lock after the event, content: {application/json: {schema: {$ref: "#/components/schemas/VeLock"}}}}
        "400": {$ref: "#/components/responses/Error"}
        "401": {$ref: "#/components/responses/Unauthorized"}
        "403": {$ref: "#/components/responses/Forbidden"}
        "409": {description: "lock_exists, no_lock, lock_expired, lock_not_expired, unlock_not_later, event_id_conflict, out_of_order", content: {application/json: {schema: {$ref: "#/components/schemas/Error"}}}}
        "413": {$ref: "#/components/responses/TooLarge"}
        "429": {$ref: "#/components/responses/Overload"}
  /v1/vehan/locks/increase:
    post:
      summary: Mirror increase_amount (body eventId, owner, amount, at; no other key)
      security: [{apiKey: []}]
      description: role indexer
      requestBody: {required: true, content: {application/json: {schema: {type: object}}}}
      responses: *veResponses
  /v1/vehan/locks/extend:
    post:
      summary: Mirror increase_unlock_time (body eventId, owner, unlockTime, at; no other key)
      security: [{apiKey: []}]
      description: role indexer
      requestBody: {required: true, content: {application/json: {schema: {type: object}}}}
      responses: *veResponses
  /v1/vehan/locks/withdraw:
    post:
      summary: Mirror withdraw (body eventId, owner, at; no other key)
      security: [{apiKey: []}]
      description: role indexer
      requestBody: {required: true, content: {application/json: {schema: {type: object}}}}
      responses: *veResponses
  /v1/vehan/{address}:
    get:
      summary: A veHAN lock and its power now (or at `at`)
      security: [{apiKey: []}]
      description: role ingest, indexer or auditor (a ledger read). No lock is amount "0", power "0".
      parameters:
        - {name: address, in: path, required: true, schema: {$ref: "#/components/schemas/Address"}}
        - {name: at, in: query, schema: {type: integer}}
      responses:
        "200": {description: lock, content: {application/json: {schema: {$ref: "#/components/schemas/VeLock"}}}}
        "400": {description: "invalid_address (field address), invalid_field (at)", content: {application/json: {schema: {$ref: "#/components/schemas/Error"}}}}
        "401": {$ref: "#/components/responses/Unauthorized"}
        "403": {$ref: "#/components/responses/Forbidden"}
        "429": {$ref: "#/components/responses/Overload"}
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
      description: role indexer
      responses:
        "201": {description: "the receipt", content: {application/json: {schema: {$ref: "#/components/schemas/CreditReceipt"}}}}
        "200": {description: "a replayed eventId: the receipt with replay true", content: {application/json: {schema: {$ref: "#/components/schemas/CreditReceipt"}}}}
        "400": {$ref: "#/components/responses/Error"}
        "401": {$ref: "#/components/responses/Unauthorized"}
        "403": {$ref: "#/components/responses/Forbidden"}
        "409": {description: "event_id_conflict (the eventId was mirrored with other fields), out_of_order", content: {application/json: {schema: {$ref: "#/components/schemas/Error"}}}}
        "413": {$ref: "#/components/responses/TooLarge"}
        "429": {$ref: "#/components/responses/Overload"}
  /v1/credits/{address}:
    get:
      summary: "Capacity this epoch {address, epoch, baseCapacity, credits, used, available} and totals {creditsBought, hanSpent, hanBurned, hanSunk} (HAN amounts as wei strings)"
      security: [{apiKey: []}]
      description: role ingest, indexer or auditor (a ledger read)
      parameters: [{name: address, in: path, required: true, schema: {$ref: "#/components/schemas/Address"}}]
      responses:
        "200": {description: capacity and totals, content: {application/json: {schema: {type: object}}}}
        "400": {description: "invalid_address (field address)", content: {application/json: {schema: {$ref: "#/components/schemas/Error"}}}}
        "401": {$ref: "#/components/responses/Unauthorized"}
        "403": {$ref: "#/components/responses/Forbidden"}
        "429": {$ref: "#/components/responses/Overload"}
  /v1/eligibility/{address}:
    get:
      summary: "Eligibility records {contributor, claimable: false, totalWeight, records[]} (future reward weight, never claimable)"
      security: [{apiKey: []}]
      description: "role ingest, indexer or auditor (a ledger read). Each record: episodeHash, epoch, quality, band,
        physics, novelty, nearDuplicate, vePower, lockRemainingS, daysSinceTge, creditsBought, hanBurnedOrSunk,
        overCapacity, weight, recordedAt"
      parameters: [{name: address, in: path, required: true, schema: {$ref: "#/components/schemas/Address"}}]
      responses:
        "200": {description: records, content: {application/json: {schema: {type: object}}}}
        "400": {description: "invalid_address (field address)", content: {application/json: {schema: {$ref: "#/components/schemas/Error"}}}}
        "401": {$ref: "#/components/responses/Unauthorized"}
        "403": {$ref: "#/components/responses/Forbidden"}
        "429": {$ref: "#/components/responses/Overload"}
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
        "413": {$ref: "#/components/responses/TooLarge"}
        "429": {$ref: "#/components/responses/CosignOverload"}
        "503": {$ref: "#/components/responses/CosignOverload"}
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
        "401": {$ref: "#/components/responses/Unauthorized"}
        "403": {$ref: "#/components/responses/Forbidden"}
        "409":
          description: "checkpoint_differs (rootHash), log_fork, entries_missing (with `holds`: the leaves it has; ask again from there), signing_conflict, timestamp_skew"
          content: {application/json: {schema: {$ref: "#/components/schemas/CosignRefusal"}}}
        "413":
          description: "too_many_entries (field entries, with `limit`: the most entries one request may carry); body_too_large"
          content: {application/json: {schema: {$ref: "#/components/schemas/CosignRefusal"}}}
        "429": {$ref: "#/components/responses/CosignOverload"}
        "503": {$ref: "#/components/responses/CosignOverload"}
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
        "401": {$ref: "#/components/responses/Unauthorized"}
        "403": {$ref: "#/components/responses/Forbidden"}
        "409":
          description: "checkpoint_differs (rootHash: the page and its proof are not a prefix of the leader's tree; nothing stored), log_fork, entries_missing (with `holds`), signing_conflict"
          content: {application/json: {schema: {$ref: "#/components/schemas/CosignRefusal"}}}
        "413":
          description: "too_many_entries (field entries or consistency, with `limit`); body_too_large"
          content: {application/json: {schema: {$ref: "#/components/schemas/CosignRefusal"}}}
        "429": {$ref: "#/components/responses/CosignOverload"}
        "503": {$ref: "#/components/responses/CosignOverload"}
  /v1/claims:
    post:
      summary: Reward claims are hard-disabled
      description: "public: whoever asks, with any key, role or body, is refused (the registry refuses every claim)"
      responses:
        "403": {description: "always {error: claims_disabled}", content: {application/json: {schema: {$ref: "#/components/schemas/Error"}}}}
  /v1/validator:
    get:
      summary: "The validatorId and its parts {validatorId, validatorVersion, mujocoVersion, robot, modelKeccak, params}"
      responses:
        "200": {description: validator identity, content: {application/json: {schema: {type: object}}}}
        "503": {description: "not_ready: no validator is loaded", content: {application/json: {schema: {$ref: "#/components/schemas/Error"}}}}
  /healthz:
    get:
      summary: "Liveness {status, logSize, oracle, domain}; 503 while shutting down or when the database cannot be read"
      responses:
        "200": {description: "up (status ok)", content: {application/json: {schema: {$ref: "#/components/schemas/Health"}}}}
        "503": {description: "status draining or db_unavailable: the same body", content: {application/json: {schema: {$ref: "#/components/schemas/Health"}}}}
  /metrics:
    get:
      summary: Prometheus text (requests by route and status, latency, episodes by band, MPJPE and foot-skate histograms, queue depth, validator seconds, log size, signatures made)
      description: "han_http_requests_total{route,method,status}, han_http_request_duration_seconds{route},
        han_episodes_total{band,status}, han_episode_mpjpe_mm and han_episode_foot_skate_cm_s (the gate's numbers of
        every submitted episode it ran: 201 accepted and 422 rejected; a 200 replay is not gated again),
        han_validator_seconds, han_validation_queue_depth, han_validation_running, han_overload_refusals_total{reason},
        han_log_size, han_oracle_signatures_made (docs/gateway_http.md)"
      responses:
        "200": {description: "the Prometheus text format", content: {"text/plain; version=0.0.4": {schema: {type: string}}}}
