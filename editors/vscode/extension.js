// Starts `rotor lsp` (stdio) for .rotor files. No build step: `npm install` fetches the client.
const vscode = require("vscode");
const { LanguageClient } = require("vscode-languageclient/node");

let client;

function activate(context) {
  const command = vscode.workspace.getConfiguration("rotor").get("path") || "rotor";
  const server = { command, args: ["lsp"] };
  client = new LanguageClient(
    "rotor",
    "Rotor language server",
    { run: server, debug: server },
    { documentSelector: [{ scheme: "file", language: "rotor" }, { scheme: "untitled", language: "rotor" }] }
  );
  context.subscriptions.push(client);
  return client.start();
}

function deactivate() {
  return client ? client.stop() : undefined;
}

module.exports = { activate, deactivate };
