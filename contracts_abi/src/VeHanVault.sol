// SPDX-License-Identifier: MIT
pragma solidity 0.8.28;

import {IHan} from "./IHan.sol";

/// @title VeHanVault: vote-escrowed HAN as Curve's VotingEscrow (SPEC §6.1).
/// @notice Lock power is non-transferable: power(t) = amount · (unlock − t) / MAXTIME, decaying to 0 at unlock.
///         No early unlock, no transfer, no payout, no burn of principal: withdraw returns all of the principal
///         at or after unlock. Every change emits an event that the gateway's indexer mirrors into its ledger.
contract VeHanVault {
    uint256 public constant WEEK = 604800;
    uint256 public constant MAXTIME = 4 * 365 * 86400;

    struct Lock {
        uint256 amount;
        uint256 unlockTime;
    }

    IHan public immutable han;
    mapping(address => Lock) public locked;
    uint256 public totalLocked;

    event LockCreated(address indexed owner, uint256 amount, uint256 unlockTime, uint256 timestamp);
    event AmountIncreased(address indexed owner, uint256 amount, uint256 timestamp);
    event LockExtended(address indexed owner, uint256 unlockTime, uint256 timestamp);
    event Withdrawn(address indexed owner, uint256 amount, uint256 timestamp);

    error ZeroAmount();
    error LockExists();
    error NoLock();
    error LockExpired();
    error LockNotExpired();
    error UnlockInPast();
    error UnlockTooFar();
    error UnlockNotLater();
    error TransferFailed();

    constructor(IHan token) {
        han = token;
    }

    function createLock(uint256 amount, uint256 unlockTime) external {
        uint256 unlock = (unlockTime / WEEK) * WEEK;
        if (amount == 0) revert ZeroAmount();
        if (locked[msg.sender].amount != 0) revert LockExists();
        if (unlock <= block.timestamp) revert UnlockInPast();
        if (unlock > block.timestamp + MAXTIME) revert UnlockTooFar();
        locked[msg.sender] = Lock(amount, unlock);
        _pull(amount);
        emit LockCreated(msg.sender, amount, unlock, block.timestamp);
    }

    function increaseAmount(uint256 amount) external {
        Lock storage l = _liveLock();
        if (amount == 0) revert ZeroAmount();
        l.amount += amount;
        _pull(amount);
        emit AmountIncreased(msg.sender, amount, block.timestamp);
    }

    function extendLock(uint256 unlockTime) external {
        Lock storage l = _liveLock();
        uint256 unlock = (unlockTime / WEEK) * WEEK;
        if (unlock <= l.unlockTime) revert UnlockNotLater();
        if (unlock > block.timestamp + MAXTIME) revert UnlockTooFar();
        l.unlockTime = unlock;
        emit LockExtended(msg.sender, unlock, block.timestamp);
    }

    function withdraw() external {
        Lock memory l = locked[msg.sender];
        if (l.amount == 0) revert NoLock();
        if (block.timestamp < l.unlockTime) revert LockNotExpired();
        delete locked[msg.sender];
        totalLocked -= l.amount;
        if (!han.transfer(msg.sender, l.amount)) revert TransferFailed();
        emit Withdrawn(msg.sender, l.amount, block.timestamp);
    }

    /// Lock power of `owner` at time `t` (0 when no lock or expired).
    function powerAt(address owner, uint256 t) public view returns (uint256) {
        Lock memory l = locked[owner];
        if (l.amount == 0 || t >= l.unlockTime) return 0;
        return (l.amount * (l.unlockTime - t)) / MAXTIME;
    }

    function balanceOf(address owner) external view returns (uint256) {
        return powerAt(owner, block.timestamp);
    }

    function _liveLock() private view returns (Lock storage l) {
        l = locked[msg.sender];
        if (l.amount == 0) revert NoLock();
        if (l.unlockTime <= block.timestamp) revert LockExpired();
    }

    function _pull(uint256 amount) private {
        totalLocked += amount;
        if (!han.transferFrom(msg.sender, address(this), amount)) revert TransferFailed();
    }
}
