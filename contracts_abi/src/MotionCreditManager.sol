// SPDX-License-Identifier: MIT
pragma solidity 0.8.28;

import {IHan} from "./IHan.sol";

/// @title MotionCreditManager: buys non-transferable Motion Credits with HAN (SPEC §6.2).
/// @notice The HAN of a purchase is routed by basis points to seven pools, in this order:
///         burn, sink, contributor, compute, anti_abuse, infrastructure, future_staker (summing to 10000).
///         Each pool gets floor(amount · bps / 10000); the remainder goes to the first pool with the largest
///         bps (the gateway's ledger routes the same way). The burn pool is burned with HAN's burn() or sent
///         to the immutable sink address, as configured at deployment. Credits are only counted here and
///         mirrored by the gateway's indexer from CreditsPurchased; they cannot be transferred.
contract MotionCreditManager {
    uint256 public constant POOLS = 7;
    uint256 private constant BURN = 0;
    uint256 private constant SINK = 1;

    IHan public immutable han;
    uint256 public immutable creditPrice;
    bool public immutable directBurn;
    address public immutable sink;
    uint16[POOLS] private bps;
    address[POOLS] private poolAddress;

    mapping(address => uint256) public creditsBought;
    uint256[POOLS] private routedTotal;

    event CreditsPurchased(address indexed buyer, uint256 hanAmount, uint256 credits, uint256[7] routed, uint256 timestamp);

    error InvalidConfig();
    error NotWholeCredits(uint256 hanAmount, uint256 creditPrice);
    error TransferFailed();

    /// @param pools receivers for contributor … future_staker (indices 2–6); entries 0 and 1 are ignored.
    constructor(IHan token, uint256 price, uint16[7] memory shares, address[7] memory pools, bool burnDirect, address sinkAddress) {
        uint256 sum;
        for (uint256 i = 0; i < POOLS; ++i) {
            sum += shares[i];
            if (i > SINK && shares[i] != 0 && pools[i] == address(0)) revert InvalidConfig();
        }
        if (price == 0 || sum != 10000 || sinkAddress == address(0)) revert InvalidConfig();
        han = token;
        creditPrice = price;
        directBurn = burnDirect;
        sink = sinkAddress;
        bps = shares;
        poolAddress = pools;
    }

    function purchase(uint256 hanAmount) external returns (uint256 credits) {
        if (hanAmount == 0 || hanAmount % creditPrice != 0) revert NotWholeCredits(hanAmount, creditPrice);
        credits = hanAmount / creditPrice;
        uint256[7] memory routed = route(hanAmount);
        creditsBought[msg.sender] += credits;
        for (uint256 i = 0; i < POOLS; ++i) {
            routedTotal[i] += routed[i];
            _pay(i, routed[i]);
        }
        emit CreditsPurchased(msg.sender, hanAmount, credits, routed, block.timestamp);
    }

    function route(uint256 amount) public view returns (uint256[7] memory out) {
        uint256 assigned;
        uint256 largest;
        for (uint256 i = 0; i < POOLS; ++i) {
            out[i] = (amount * bps[i]) / 10000;
            assigned += out[i];
            if (bps[i] > bps[largest]) largest = i;
        }
        out[largest] += amount - assigned;
    }

    function routingBps() external view returns (uint16[7] memory) {
        return bps;
    }

    function poolTotals() external view returns (uint256[7] memory) {
        return routedTotal;
    }

    function _pay(uint256 pool, uint256 amount) private {
        if (amount == 0) return;
        bool ok;
        if (pool == BURN && directBurn) {
            ok = han.transferFrom(msg.sender, address(this), amount);
            if (ok) han.burn(amount);
        } else {
            address to = (pool == BURN || pool == SINK) ? sink : poolAddress[pool];
            ok = han.transferFrom(msg.sender, to, amount);
        }
        if (!ok) revert TransferFailed();
    }
}
