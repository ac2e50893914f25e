// The local test chain: hardhat@2's in-process EVM, served by `hardhat node` (started by start_node.mjs).
// Accounts are funded by the tests themselves (hardhat_setBalance on keys they generate).
module.exports = {
  networks: { hardhat: { chainId: 31337, hardfork: 'cancun', mining: { auto: true, interval: 0 } } },
};
