// SPDX-License-Identifier: MIT
pragma solidity 0.8.28;

/// @title ProofRegistry: verifies the oracle's EIP-712 signatures (SPEC §3) and anchors log checkpoints (SPEC §7).
/// @notice Signatures are 65 bytes r‖s‖v with v ∈ {27, 28} and low s (EIP-2); anything else is refused.
///         A digest is accepted only with at least `quorum` distinct signers from the registered oracle set.
contract ProofRegistry {
    struct PhysicsMetrics {
        bool survived;
        uint32 trackedMs;
        uint32 mpjpeMicrometers;
        uint32 footSkateMicrometersPerSecond;
        uint16 residualBps;
        uint16 assistBps;
    }

    struct MotionAttestation {
        bytes32 episodeHash;
        address contributor;
        bytes32 taskId;
        uint16 qualityBps;
        PhysicsMetrics physics;
        uint8 band;
        bytes32 validatorId;
        uint64 timestamp;
    }

    /// Why a signature was not counted (0 = counted).
    enum SigStatus { Ok, BadLength, BadV, HighS, NoSigner, NotOracle, Duplicate }

    string public constant NAME = "Humanoid Network Oracle";
    string public constant VERSION = "1";
    bytes32 public constant DOMAIN_TYPEHASH =
        keccak256("EIP712Domain(string name,string version,uint256 chainId,address verifyingContract)");
    bytes32 public constant PHYSICS_TYPEHASH = keccak256(
        "PhysicsMetrics(bool survived,uint32 trackedMs,uint32 mpjpeMicrometers,uint32 footSkateMicrometersPerSecond,uint16 residualBps,uint16 assistBps)"
    );
    bytes32 public constant ATTESTATION_TYPEHASH = keccak256(
        "MotionAttestation(bytes32 episodeHash,address contributor,bytes32 taskId,uint16 qualityBps,PhysicsMetrics physics,uint8 band,bytes32 validatorId,uint64 timestamp)PhysicsMetrics(bool survived,uint32 trackedMs,uint32 mpjpeMicrometers,uint32 footSkateMicrometersPerSecond,uint16 residualBps,uint16 assistBps)"
    );
    bytes32 public constant CHECKPOINT_TYPEHASH = keccak256("LogCheckpoint(uint64 treeSize,bytes32 rootHash,uint64 timestamp)");
    /// secp256k1n / 2: the largest low s (EIP-2).
    uint256 private constant HALF_N = 0x7FFFFFFFFFFFFFFFFFFFFFFFFFFFFFFF5D576E7357A4501DDFE92F46681B20A0;

    address public admin;
    address[] private oracleList;
    mapping(address => bool) public isOracle;
    uint256 public quorum;

    mapping(uint64 => bytes32) public rootOf;
    mapping(uint64 => uint64) public anchoredAt;
    uint64 public latestTreeSize;

    event OracleSetChanged(address[] oracles, uint256 quorum);
    event AdminChanged(address indexed previousAdmin, address indexed newAdmin);
    event CheckpointAnchored(
        uint64 indexed treeSize, bytes32 rootHash, uint64 timestamp, bytes32 digest, address indexed submitter, uint256 signers
    );

    error NotAdmin();
    error InvalidOracleSet();
    error SignatureRejected(uint256 index, SigStatus status);
    error QuorumNotMet(uint256 signers, uint256 required);
    error RootConflict(uint64 treeSize, bytes32 storedRoot, bytes32 offeredRoot);

    constructor(address[] memory oracles, uint256 m) {
        admin = msg.sender;
        _setOracleSet(oracles, m);
    }

    modifier onlyAdmin() {
        if (msg.sender != admin) revert NotAdmin();
        _;
    }

    function setOracleSet(address[] calldata oracles, uint256 m) external onlyAdmin {
        _setOracleSet(oracles, m);
    }

    function transferAdmin(address newAdmin) external onlyAdmin {
        emit AdminChanged(admin, newAdmin);
        admin = newAdmin;
    }

    function oracleSet() external view returns (address[] memory) {
        return oracleList;
    }

    function domainSeparator() public view returns (bytes32) {
        return keccak256(
            abi.encode(DOMAIN_TYPEHASH, keccak256(bytes(NAME)), keccak256(bytes(VERSION)), block.chainid, address(this))
        );
    }

    function attestationDigest(MotionAttestation calldata a) public view returns (bytes32) {
        PhysicsMetrics calldata p = a.physics;
        bytes32 physicsHash = keccak256(
            abi.encode(
                PHYSICS_TYPEHASH,
                p.survived,
                p.trackedMs,
                p.mpjpeMicrometers,
                p.footSkateMicrometersPerSecond,
                p.residualBps,
                p.assistBps
            )
        );
        bytes32 structHash = keccak256(
            abi.encode(
                ATTESTATION_TYPEHASH,
                a.episodeHash,
                a.contributor,
                a.taskId,
                a.qualityBps,
                physicsHash,
                a.band,
                a.validatorId,
                a.timestamp
            )
        );
        return _typedDigest(structHash);
    }

    function checkpointDigest(uint64 treeSize, bytes32 rootHash, uint64 timestamp) public view returns (bytes32) {
        return _typedDigest(keccak256(abi.encode(CHECKPOINT_TYPEHASH, treeSize, rootHash, timestamp)));
    }

    /// @notice true when at least `quorum` distinct registered oracles signed the attestation and every
    ///         signature given is valid; false otherwise (never reverts for a bad signature).
    function verifyAttestation(MotionAttestation calldata a, bytes[] calldata signatures) external view returns (bool) {
        (SigStatus status,, uint256 signers) = _countSigners(attestationDigest(a), signatures);
        return status == SigStatus.Ok && signers >= quorum;
    }

    function verifyCheckpoint(uint64 treeSize, bytes32 rootHash, uint64 timestamp, bytes[] calldata signatures)
        external
        view
        returns (bool)
    {
        (SigStatus status,, uint256 signers) = _countSigners(checkpointDigest(treeSize, rootHash, timestamp), signatures);
        return status == SigStatus.Ok && signers >= quorum;
    }

    /// @notice Anchors a quorum-signed LogCheckpoint. One root per tree size: the same root again is a no-op
    ///         (returns false, no event), a different one reverts RootConflict.
    function anchorCheckpoint(uint64 treeSize, bytes32 rootHash, uint64 timestamp, bytes[] calldata signatures)
        external
        returns (bool)
    {
        bytes32 digest = checkpointDigest(treeSize, rootHash, timestamp);
        (SigStatus status, uint256 index, uint256 signers) = _countSigners(digest, signatures);
        if (status != SigStatus.Ok) revert SignatureRejected(index, status);
        if (signers < quorum) revert QuorumNotMet(signers, quorum);
        bytes32 stored = rootOf[treeSize];
        if (stored != bytes32(0)) {
            if (stored != rootHash) revert RootConflict(treeSize, stored, rootHash);
            return false;
        }
        rootOf[treeSize] = rootHash;
        anchoredAt[treeSize] = uint64(block.timestamp);
        if (treeSize > latestTreeSize) latestTreeSize = treeSize;
        emit CheckpointAnchored(treeSize, rootHash, timestamp, digest, msg.sender, signers);
        return true;
    }

    function _typedDigest(bytes32 structHash) private view returns (bytes32) {
        return keccak256(abi.encodePacked("\x19\x01", domainSeparator(), structHash));
    }

    function _setOracleSet(address[] memory oracles, uint256 m) private {
        if (m == 0 || m > oracles.length) revert InvalidOracleSet();
        for (uint256 i = 0; i < oracleList.length; ++i) isOracle[oracleList[i]] = false;
        for (uint256 i = 0; i < oracles.length; ++i) {
            if (oracles[i] == address(0) || isOracle[oracles[i]]) revert InvalidOracleSet();
            isOracle[oracles[i]] = true;
        }
        oracleList = oracles;
        quorum = m;
        emit OracleSetChanged(oracles, m);
    }

    /// Counts distinct oracle signers; stops at the first signature that is malformed, from a non-oracle or
    /// repeated, and says which and why.
    function _countSigners(bytes32 digest, bytes[] calldata signatures)
        private
        view
        returns (SigStatus status, uint256 index, uint256 signers)
    {
        address[] memory seen = new address[](signatures.length);
        for (uint256 i = 0; i < signatures.length; ++i) {
            address signer;
            (signer, status) = _recover(digest, signatures[i]);
            if (status == SigStatus.Ok && !isOracle[signer]) status = SigStatus.NotOracle;
            for (uint256 j = 0; j < i && status == SigStatus.Ok; ++j) {
                if (seen[j] == signer) status = SigStatus.Duplicate;
            }
            if (status != SigStatus.Ok) return (status, i, signers);
            seen[i] = signer;
            ++signers;
        }
        return (SigStatus.Ok, 0, signers);
    }

    function _recover(bytes32 digest, bytes calldata sig) private pure returns (address, SigStatus) {
        if (sig.length != 65) return (address(0), SigStatus.BadLength);
        bytes32 r = bytes32(sig[0:32]);
        bytes32 s = bytes32(sig[32:64]);
        uint8 v = uint8(sig[64]);
        if (v != 27 && v != 28) return (address(0), SigStatus.BadV);
        if (uint256(s) > HALF_N) return (address(0), SigStatus.HighS);
        address signer = ecrecover(digest, v, r, s);
        if (signer == address(0)) return (address(0), SigStatus.NoSigner);
        return (signer, SigStatus.Ok);
    }
}
