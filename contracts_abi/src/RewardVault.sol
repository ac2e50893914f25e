// SPDX-License-Identifier: MIT
pragma solidity 0.8.28;

/// @title RewardVault: reward claims are hard-disabled (SPEC §6.3).
/// @notice Every claim entry point reverts ClaimsDisabled. There is no setting, owner or upgrade path that
///         enables them, and the vault has no function that moves funds out.
contract RewardVault {
    bool public constant CLAIMS_ENABLED = false;

    error ClaimsDisabled();

    function claim(uint64) external pure {
        revert ClaimsDisabled();
    }

    function claimFor(address, uint64) external pure {
        revert ClaimsDisabled();
    }

    function claimBatch(uint64[] calldata) external pure {
        revert ClaimsDisabled();
    }

    function claimable(address) external pure returns (uint256) {
        return 0;
    }
}
