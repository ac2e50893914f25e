// SPDX-License-Identifier: MIT
pragma solidity 0.8.28;

/// @title EligibilityRegistry: public record of future reward weight per epoch (SPEC §6.3).
/// @notice The oracle's publisher records, per epoch, the root of the eligibility records and the total
///         weight. This is a record only: nothing here is claimable, and no function pays anything.
contract EligibilityRegistry {
    struct EpochRecord {
        bytes32 eligibilityRoot;
        uint256 totalWeight;
        uint64 records;
        uint64 recordedAt;
    }

    address public immutable publisher;
    mapping(uint64 => EpochRecord) public epochs;

    event EpochRecorded(uint64 indexed epoch, bytes32 eligibilityRoot, uint256 totalWeight, uint64 records);

    error NotPublisher();
    error AlreadyRecorded(uint64 epoch);

    constructor(address publisherAddress) {
        publisher = publisherAddress;
    }

    function recordEpoch(uint64 epoch, bytes32 eligibilityRoot, uint256 totalWeight, uint64 records) external {
        if (msg.sender != publisher) revert NotPublisher();
        if (epochs[epoch].recordedAt != 0) revert AlreadyRecorded(epoch);
        epochs[epoch] = EpochRecord(eligibilityRoot, totalWeight, records, uint64(block.timestamp));
        emit EpochRecorded(epoch, eligibilityRoot, totalWeight, records);
    }
}
