// SPDX-License-Identifier: MIT
pragma solidity 0.8.28;

/// The parts of the HAN token (ERC-20 with burn) that the protocol contracts use.
interface IHan {
    function transfer(address to, uint256 amount) external returns (bool);
    function transferFrom(address from, address to, uint256 amount) external returns (bool);
    function burn(uint256 amount) external;
}
