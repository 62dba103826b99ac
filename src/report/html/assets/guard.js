// Runs before anything else on the page: keeps every error, console.error and blocked
// resource it meets, so the self-test (#selftest, chart.js) can report them.
window.rotorErrors = [];
window.addEventListener('error', function (e) {
  window.rotorErrors.push('error: ' + (e.message || (e.target && e.target.tagName) || 'unknown'));
}, true);
window.addEventListener('unhandledrejection', function (e) {
  window.rotorErrors.push('unhandled rejection: ' + String(e.reason));
});
document.addEventListener('securitypolicyviolation', function (e) {
  window.rotorErrors.push('blocked: ' + e.violatedDirective + ' ' + e.blockedURI);
});
(function () {
  var original = console.error;
  console.error = function () {
    window.rotorErrors.push('console.error: ' + Array.prototype.join.call(arguments, ' '));
    return original.apply(console, arguments);
  };
})();
